"""[synonyms] in world files: other nouns for a kind ("table" for a desk), read, checked and given to language."""

from __future__ import annotations

from pathlib import Path

import pytest
from world_text import line_of, write

from nlu import words as W
from repl.world_language import entities
from sim2d import WorldError, list_worlds, load_world_spec

WORLDS = Path(__file__).resolve().parents[2] / "sim2d" / "worlds"
OFFICE = (WORLDS / "office.toml").read_text()
BLOCKS = (WORLDS / "blocks.toml").read_text()
KITCHEN = (WORLDS / "kitchen.toml").read_text()
SHIPPED = '[synonyms]\ndesk = ["table"]\nblock = ["brick"]\n'


def with_synonyms(text: str, table: str, shipped: str = SHIPPED) -> str:
    """The world text with its [synonyms] table replaced by `table`."""
    assert shipped in text
    return text.replace(shipped, table)


def error(tmp_path: Path, text: str) -> WorldError:
    with pytest.raises(WorldError) as e:
        load_world_spec(write(tmp_path, text))
    return e.value


def test_a_world_file_with_synonyms_loads_and_its_entities_carry_them(tmp_path: Path) -> None:
    text = with_synonyms(OFFICE, '[synonyms]\ndesk = ["table", "work table"]\nblock = ["brick"]\n')
    spec = load_world_spec(write(tmp_path, text))
    assert spec.synonyms == (("desk", ("table", "work table")), ("block", ("brick",)))
    assert spec.synonyms_of("desk") == ("table", "work table") and spec.synonyms_of("robot") == ()
    by_symbol = {e.symbol: e for e in entities(spec)}
    assert by_symbol["alpha_desk"].synonyms == by_symbol["beta_desk"].synonyms == ("table", "work table")
    assert by_symbol["red_block"].synonyms == by_symbol["blue_block"].synonyms == ("brick",)


def test_synonyms_are_optional(tmp_path: Path) -> None:
    spec = load_world_spec(write(tmp_path, with_synonyms(OFFICE, "")))
    assert spec.synonyms == () and spec.synonyms_of("desk") == ()
    assert all(e.synonyms == () for e in entities(spec))


def test_a_multi_word_kind_is_a_quoted_key(tmp_path: Path) -> None:
    shipped = '[synonyms]\nbin = ["container"]\nplate = ["dish"]\n'
    text = with_synonyms(KITCHEN, '[synonyms]\n"peanut butter" = ["spread"]\n', shipped)
    spec = load_world_spec(write(tmp_path, text))
    assert spec.synonyms_of("peanut butter") == ("spread",)
    bad = with_synonyms(KITCHEN, '[synonyms]\n"peanut butter" = "spread"\n', shipped)
    assert error(tmp_path, bad).line == line_of(bad, '"peanut butter" =')


def test_a_key_must_be_a_kind_in_the_world(tmp_path: Path) -> None:
    bad = with_synonyms(OFFICE, '[synonyms]\ndesk = ["table"]\nchair = ["seat"]\n')
    e = error(tmp_path, bad)
    assert e.line == line_of(bad, "chair =")
    assert "[synonyms]: 'chair' is not the kind of any place or object (kinds: desk, block)" in str(e)


@pytest.mark.parametrize("value, message", [
    ('"table"', "'desk' must be an array of other nouns for it, e.g. [\"table\"], not 'table'"),
    ("[]", "'desk' must be an array of other nouns for it"),
    ("[3]", "'desk' holds 3, not a noun in lowercase words"),
    ('[""]', "'desk' holds '', not a noun in lowercase words"),
    ('["Table"]', "'desk' holds 'Table', not a noun in lowercase words"),
    ('["work  table"]', "'desk' holds 'work  table', not a noun in lowercase words"),
    ('["table!"]', "'desk' holds 'table!', not a noun in lowercase words"),
])
def test_a_value_must_be_an_array_of_lowercase_nouns(tmp_path: Path, value: str, message: str) -> None:
    bad = with_synonyms(OFFICE, f"[synonyms]\ndesk = {value}\n")
    e = error(tmp_path, bad)
    assert message in str(e) and e.line == line_of(bad, "desk ="), str(e)


def test_synonyms_must_be_a_table(tmp_path: Path) -> None:
    bad = with_synonyms(OFFICE, "").replace('name = "office"', 'name = "office"\nsynonyms = ["table"]', 1)
    e = error(tmp_path, bad)
    assert "'synonyms' must be a table" in str(e) and e.line == line_of(bad, "synonyms =")


def test_a_synonym_may_not_be_the_kind_of_another_thing(tmp_path: Path) -> None:
    # in the blocks world "table" is a real kind: it cannot also be another noun for a block
    bad = with_synonyms(BLOCKS, '[synonyms]\nblock = ["brick", "table"]\n',
                        '[synonyms]\nblock = ["brick"]\nbox = ["crate"]\n')
    e = error(tmp_path, bad)
    assert "[synonyms]: 'block' lists 'table', which is already the kind of 'white_table' in this world" in str(e)
    assert e.line == line_of(bad, "block =")
    bad = with_synonyms(OFFICE, '[synonyms]\ndesk = ["block"]\n')
    assert "'desk' lists 'block', which is already the kind of 'red_block'" in str(error(tmp_path, bad))
    bad = with_synonyms(OFFICE, '[synonyms]\ndesk = ["desk"]\n')
    assert "'desk' lists itself" in str(error(tmp_path, bad))


@pytest.mark.parametrize("noun, what", [
    ("alpha", "a word of the label of 'alpha_desk'"),
    ("red", "the colour of 'red_block'"),
    ("cube", "the shape of 'red_block'"),
])
def test_a_synonym_may_not_be_a_name_or_descriptor_word(tmp_path: Path, noun: str, what: str) -> None:
    bad = with_synonyms(OFFICE, f'[synonyms]\nblock = ["brick", "{noun}"]\n')
    assert f"'block' lists {noun!r}, which is already {what} in this world" in str(error(tmp_path, bad))


def test_a_default_shape_counts_as_a_word_of_the_world(tmp_path: Path) -> None:
    # the blocks world's boxes give no shape, so they are "cube"s: "the red cube" already means the red box
    bad = with_synonyms(BLOCKS, '[synonyms]\nblock = ["cube"]\n', '[synonyms]\nblock = ["brick"]\nbox = ["crate"]\n')
    assert "'block' lists 'cube', which is already the shape of 'red_box'" in str(error(tmp_path, bad))


def test_a_synonym_may_not_repeat(tmp_path: Path) -> None:
    bad = with_synonyms(OFFICE, '[synonyms]\ndesk = [\n  "table",\n  "bench",\n  "table",\n]\n')
    e = error(tmp_path, bad)
    assert "[synonyms]: 'desk' lists 'table' twice" in str(e)
    assert e.line == line_of(bad, '"table"', 1)  # the repeat's own line
    bad = with_synonyms(OFFICE, '[synonyms]\ndesk = ["table"]\nblock = ["table"]\n')
    e = error(tmp_path, bad)
    assert "[synonyms]: 'block' lists 'table' already as a synonym of 'desk'" in str(e)
    assert e.line == line_of(bad, "block =") and str(e).startswith(str(tmp_path))


SHIPPED_SYNONYMS = {
    "office": {"desk": ("table",), "block": ("brick",)},
    "blocks": {"block": ("brick",), "box": ("crate",)},
    "tools": {"bench": ("table",), "wrench": ("spanner",), "screwdriver": ("driver",)},
    "kitchen": {"bin": ("container",), "plate": ("dish",)},
    "map": {"lake": ("pond",), "city": ("town",), "forest": ("woods",)},
}


@pytest.mark.parametrize("world", sorted(SHIPPED_SYNONYMS))
def test_the_shipped_worlds_load_with_their_synonyms(world: str) -> None:
    assert world in list_worlds()
    spec = load_world_spec(world)
    assert dict(spec.synonyms) == SHIPPED_SYNONYMS[world]
    for e in entities(spec):
        assert e.synonyms == SHIPPED_SYNONYMS[world].get(e.kind, ()), e.symbol


def test_shipped_synonyms_are_not_the_robots_own_words() -> None:
    fixed = {*W.VERBS, *W.FUNCTION_WORDS, *W.EDITING_TERMS, *W.FILLERS, *W.SEQUENCE_WORDS, *W.TEACHING_PHRASES,
             *W.GENERAL_NOUNS.values(), *W.NUMBERS}
    for world in list_worlds():
        for kind, nouns in load_world_spec(world).synonyms:
            assert not set(nouns) & fixed, (world, kind)


def test_the_schema_comment_documents_synonyms_alike_in_every_world() -> None:
    comments = {p.name: [ln for ln in p.read_text().splitlines() if ln.startswith("#   [synonyms]")]
                for p in WORLDS.glob("*.toml")}
    assert len(comments) == len(list_worlds()) and all(len(c) == 1 for c in comments.values())
    assert len({c[0] for c in comments.values()}) == 1
