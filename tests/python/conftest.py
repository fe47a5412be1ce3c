import os
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
# Use the package from this checkout (the build copies _core next to it).
sys.path.insert(0, str(ROOT / "bindings" / "python"))
os.environ.setdefault("MPLBACKEND", "Agg")
