"""midair over dask arrays: the same solve() on chunks, for work beyond one machine.

    >>> import dask.array as da, midair.dask
    >>> v0 = da.random.uniform(20, 40, size=10**8, chunks=10**6)
    >>> r = midair.dask.solve(v0, 45, vterm=30)      # lazy: dask arrays
    >>> r["range"].mean().compute()                    # on a dask.distributed cluster too

Each chunk goes through midair.solve's batch path (the GIL released, one thread per task:
dask supplies the parallelism). Inputs are broadcast like numpy; numbers and strings with
units may stand beside dask arrays; numpy arrays are wrapped as dask arrays.
"""
from __future__ import annotations

import dask.array as da
import numpy as np

import midair as _midair

_KEYS = tuple(_midair.CHARACTERISTICS) + ("status",)


def _block(names, fixed, *blocks):
    r = _midair.solve(**dict(zip(names, blocks)), **fixed, threads=1)
    out = np.empty((len(_KEYS),) + np.shape(r.status), dtype=np.float64)
    for i, key in enumerate(_midair.CHARACTERISTICS):
        out[i] = getattr(r, key)
    out[-1] = r.status
    return out


def solve(v0, angle, **kwargs) -> dict:
    """midair.solve over dask arrays: returns {characteristic: dask array, "status": dask
    array of uint8}, lazily, chunked like the broadcast inputs. kwargs as midair.solve
    (drag, air, g, heights, wind, model, step, units); numeric ones may be dask arrays."""
    kwargs = dict(kwargs, v0=v0, angle=angle)
    kwargs.pop("threads", None)
    arrays, fixed = {}, {}
    for name, x in kwargs.items():
        if x is not None and (isinstance(x, da.Array) or hasattr(x, "shape") or isinstance(x, (list, tuple))):
            arrays[name] = da.asarray(x)
        elif x is not None:
            fixed[name] = x
    if not arrays:
        raise TypeError("midair.dask.solve: give at least one array input (or use midair.solve)")
    names = list(arrays)
    blocks = da.broadcast_arrays(*arrays.values())
    blocks = da.core.unify_chunks(*sum(([b, tuple(range(b.ndim))] for b in blocks), []))[1]
    stacked = da.map_blocks(_block, names, fixed, *blocks, new_axis=0, chunks=((len(_KEYS),),) + blocks[0].chunks,
                            dtype=np.float64, meta=np.empty((0,) * (blocks[0].ndim + 1)))
    out = {key: stacked[i] for i, key in enumerate(_midair.CHARACTERISTICS)}
    out["status"] = stacked[-1].astype(np.uint8)
    return out
