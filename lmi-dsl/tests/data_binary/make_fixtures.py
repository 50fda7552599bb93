"""Writes the small binary fixtures of lmi-dsl/tests/data_binary.rs.

    pip install numpy scipy
    python3 lmi-dsl/tests/data_binary/make_fixtures.py

The files are checked in, so the Rust tests need no Python; this script
says how each was made (and remakes them).
"""
import os

import numpy as np
import scipy.io
import scipy.sparse

here = os.path.dirname(os.path.abspath(__file__))


def path(name):
    return os.path.join(here, name)


a = np.array([[1.0, 2.0, 3.0], [4.0, 5.0, 6.5]])
np.save(path("a_f8_c.npy"), a)
np.save(path("a_f8_fortran.npy"), np.asfortranarray(a))
np.save(path("a_f4.npy"), np.array([[1.5, -2.0], [0.25, 4.0]], dtype=np.float32))
np.save(path("col_i4.npy"), np.array([1, -2, 3], dtype=np.int32))
np.save(path("a_f8_big_endian.npy"), np.array([[1.0, 2.0], [3.0, 4.0]], dtype=">f8"))
np.save(path("bad_3d.npy"), np.zeros((2, 2, 2)))
np.save(path("bad_complex.npy"), np.array([1 + 2j, 3 - 1j]))
nan = a.copy()
nan[1, 0] = np.nan
np.save(path("bad_nan.npy"), nan)
with open(path("a_f8_c.npy"), "rb") as f:
    whole = f.read()
with open(path("bad_truncated.npy"), "wb") as f:
    f.write(whole[:-4])

named = {"A": a, "B": np.array([[7.0], [8.0]]), "n": 3.0, "k": np.array([[1, 2]], dtype=np.int16)}
scipy.io.savemat(path("named.mat"), named, do_compression=False)
scipy.io.savemat(path("named_z.mat"), named, do_compression=True)
scipy.io.savemat(
    path("mixed.mat"),
    {
        "A": a,
        "label": "hello",
        "Z": np.array([[1 + 1j, 2.0]]),
        "S": scipy.sparse.csc_matrix(np.eye(2)),
        "C": np.array([[1.0, "x"]], dtype=object),
    },
    do_compression=True,
)
bad = a.copy()
bad[0, 2] = np.inf
scipy.io.savemat(path("bad_inf.mat"), {"A": bad})
scipy.io.savemat(path("bad_3d.mat"), {"T": np.zeros((2, 2, 2))})

# A v7.3 file is HDF5 with a 512-byte MATLAB header in front; only the
# front matters to the reader, which must refuse it.
head = b"MATLAB 7.3 MAT-file, Platform: GLNXA64, Created on: Mon Jan  1 00:00:00 2024 HDF5 schema 1.00 ."
head = head.ljust(116, b" ") + b"\0" * 8 + b"\x00\x02" + b"IM"
with open(path("v73.mat"), "wb") as f:
    f.write(head.ljust(512, b"\0") + b"\x89HDF\r\n\x1a\n" + b"\0" * 64)
