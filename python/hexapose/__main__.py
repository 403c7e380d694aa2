"""`python -m hexapose`: the `hexapose` command (see `hexapose.cli`)."""

from .cli import main

raise SystemExit(main())
