"""Stage 2, the HDF5 records.

Enters: run records (stage 1) and the identities each must carry (pipeline.runs).
Leaves: results/<scene>/records_{dt,2dt}.h5 and the window's window.h5 (store.py, h5py, a group
per chain, every array checked on reading), each run's identity (identity.py), atomic writes and
safe reads of every stored file (files.py), and the two spacings with Richardson's estimate
(steps.py).  Imports stage 1 only."""
