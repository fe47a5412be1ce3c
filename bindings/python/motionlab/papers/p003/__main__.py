"""``python -m motionlab.papers.p003 compare [--seeds N] [--out results.csv] ...``: the seed comparison."""
from .tasks import main

raise SystemExit(main())
