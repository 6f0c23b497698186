"""The hostile kinds of repl/fuzz_hostile.py as cases of `doinstead fuzz`: their weights, and each as a
method-like callable on the fuzzer (it reads the fuzzer's random source and session, and records findings)."""
from __future__ import annotations

from typing import Any, Callable

from repl import fuzz_hostile as H

# kind -> weight, beside fuzz.py's own (grammar 40, salad 20, hostile 15, command 10, fault 10, file 5)
HOSTILE_KINDS = {"hostile_file": 4, "heard_line": 2, "odd_moment": 3}


def hostile_cases(fuzz: Any) -> dict[str, Callable[[], None]]:
    def record(kind: str, result: tuple[str, str | None]) -> None:
        given, finding = result
        fuzz.said = given
        fuzz.f.files += kind != "odd_moment"
        if finding is not None:
            fuzz.finding(f"{kind}: {finding} (world {fuzz.session.world_name})")

    return {"hostile_file": lambda: record("hostile_file", H.file_case(fuzz.rnd)),
            "heard_line": lambda: record("heard_line", H.heard_line_case(fuzz.rnd)),
            "odd_moment": lambda: record("odd_moment", H.odd_moment_case(fuzz.rnd, fuzz.session))}
