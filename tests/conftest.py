import sys
from pathlib import Path

# make tests/validation/paper_bridges.py importable as `paper_bridges`
sys.path.insert(0, str(Path(__file__).parent / "validation"))

import os  # noqa: E402

# small matrices: BLAS threads only add overhead (as the CLI does); results are unchanged
for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")
