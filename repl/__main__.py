"""`python -m repl` runs the doinstead command."""
import sys

from repl.cli import main

sys.exit(main())
