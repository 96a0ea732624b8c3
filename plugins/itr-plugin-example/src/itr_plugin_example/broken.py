"""An entry point that fails on import, on purpose (see the README)."""

raise ImportError("this example plug-in is broken on purpose")
