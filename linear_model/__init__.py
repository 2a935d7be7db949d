"""The paper's linear model, its controllers and their design (no simulation harness here)."""

import os

# Every matrix this project factors or exponentiates is at most about 12 x 12 (Riccati
# solutions, scipy.linalg.expm for the discretisations). On those, OpenBLAS's worker threads
# cost some 50 times the work (expm of a 6 x 6: 2 ms threaded, 35 us on one thread, measured)
# and then spin on the other core: an LQR batch of 10,000 landings used 1 s of CPU more than
# its wall time. OpenBLAS reads this when it is loaded (scipy's BLAS is loaded after this
# package; numpy's too unless numpy was imported first); a value already set wins.
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
