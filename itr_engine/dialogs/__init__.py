"""The YAML flows shipped with itr_engine (installed as ``itr_engine.dialogs``)."""
