"""`python -m repl` runs the doinstead command."""
from repl.cli import run

run()
