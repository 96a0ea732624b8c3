"""Benchmarks behind ``itr bench NAME``, one module each: engine, dialogue, perception,
clutter, serve, startup. Heavy, so never imported by the engine; the CLI imports one when
it runs."""
