"""``python -m schemas``: print, write or check the README key tables (:mod:`schemas.tables`)."""

import sys

from .tables import main

sys.exit(main())
