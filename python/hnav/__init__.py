"""hnav for Python: the library of *Robot Navigation in Human Environments* on numpy arrays.

Submodules (those whose C++ module was built; ``hnav.systems`` lists them):

- ``hnav.tsp``: ``solve(points=... | matrix=... | file=..., exact=..., time_limit=...)``
- ``hnav.map``: ``load(path)`` and ``Map`` (cells as a numpy array)
- ``hnav.explore``: ``run(map, graph, start, strategy=...)``, ``bench(...)``, ``Graph``, ``load_graph``
- ``hnav.directions``: ``WalkingMap(path)``, ``.route(from, to)``, ``.describe(route, model=..., seed=...)``
- ``hnav.features``: ``describe(rgb, depth, camera, keypoints=None, descriptor="ours")``

Options classes take keyword arguments and every Options/Summary object has ``to_dict()``. Bad input raises
``hnav.InputError`` (a ``ValueError``) whose ``source`` (also ``file``), ``line`` and ``detail`` say what is wrong.
"""

import sys as _sys

from . import _hnav
from ._hnav import InputError, __version__, systems

for _name in systems:
    globals()[_name] = getattr(_hnav, _name)
    # `import hnav.tsp` and `from hnav.tsp import solve` work as for a package's own modules.
    _sys.modules[f"{__name__}.{_name}"] = getattr(_hnav, _name)

__all__ = ["InputError", "__version__", "systems", *systems]
