"""Data files only (a package so that setuptools ships them without a warning)."""
