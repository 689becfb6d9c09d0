#!/usr/bin/env python3
"""Times SciPy's eigsh (ARPACK, shift-invert) on the matrices that
spectrum_bench --export wrote: the k smallest eigenpairs of W phi = lambda M phi.

    OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 python3 bench/scipy_eigsh.py DIR [-k 300] [--repeat 5]
"""
import argparse
import statistics
import time

import numpy as np
import scipy.io
import scipy.sparse.linalg as sla


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("dir")
    ap.add_argument("-k", type=int, default=300)
    ap.add_argument("--repeat", type=int, default=5)
    args = ap.parse_args()
    W = scipy.io.mmread(f"{args.dir}/W.mtx").tocsc()
    M = scipy.io.mmread(f"{args.dir}/M.mtx").tocsc()
    # The same shift isc uses: just below zero, on the scale of M^-1 W.
    scale = np.mean(np.abs(W.diagonal() / M.diagonal()))
    sigma = -1e-6 * scale
    times = []
    values = None
    for _ in range(args.repeat):
        start = time.perf_counter()
        values, _ = sla.eigsh(W, k=args.k, M=M, sigma=sigma, which="LM", tol=1e-10)
        times.append(time.perf_counter() - start)
    values = np.sort(values)
    print(f"{'scipy eigsh (ARPACK shift-invert)':<36} {statistics.median(times):10.3f}   lambda_k = {values[-1]:.6g}")


if __name__ == "__main__":
    main()
