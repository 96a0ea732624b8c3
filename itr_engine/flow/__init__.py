"""Flow files: safe YAML loading, validation, compilation to a transitions machine."""
