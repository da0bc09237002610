#!/usr/bin/python3
"""Read a Raceway sweep dataset: the module `raceway.dataset` of the Python package under its old
name, for scripts that `import raceway_dataset` and for the sweep plots of `raceway report`.

    /usr/bin/python3 python/raceway_dataset.py DATASET.h5 --summary
    /usr/bin/python3 python/raceway_dataset.py DATASET.h5 --csv cases.csv

The reader itself is python/raceway/dataset.py (docs/dataset.md, docs/python.md). It is pure
Python: this works without the compiled module.
"""

import glob
import os
import sys

_HERE = os.path.dirname(os.path.abspath(__file__))


def _find_package():
    """Put the directory holding the `raceway` package on sys.path: beside this file in the
    source tree (python/raceway), <prefix>/lib/python3*/... when installed in share/raceway."""
    prefix = os.path.dirname(os.path.dirname(_HERE))
    candidates = [_HERE] + sorted(glob.glob(os.path.join(prefix, "lib", "python3*", "*-packages")))
    for directory in candidates:
        if os.path.isfile(os.path.join(directory, "raceway", "dataset.py")):
            if directory not in sys.path:
                sys.path.insert(0, directory)
            return


_find_package()
from raceway.dataset import *  # noqa: E402,F401,F403  (the old module's names)
from raceway.dataset import case_count, load, main, summary, write_csv  # noqa: E402,F401

if __name__ == "__main__":
    sys.exit(main())
