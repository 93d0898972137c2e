import sys
from pathlib import Path

# make tests/validation/paper_bridges.py importable as `paper_bridges`
sys.path.insert(0, str(Path(__file__).parent / "validation"))
