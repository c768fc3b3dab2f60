"""The squashpose Python module: beside the add-on in its package, or on
sys.path (a build tree, PYTHONPATH) when the add-on runs from the sources."""
try:
    from . import squashpose as sp  # noqa: F401  (the packaged add-on)
except ImportError:
    import squashpose as sp  # noqa: F401
