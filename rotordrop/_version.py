"""The package version, in a module of its own so that any submodule can read it without
importing the top-level package (which would make an import cycle)."""
__version__ = "0.1.0"
