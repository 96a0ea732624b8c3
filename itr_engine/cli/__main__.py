"""``python -m itr_engine.cli``: the ``itr`` command."""

import sys

from .main import main

sys.exit(main())
