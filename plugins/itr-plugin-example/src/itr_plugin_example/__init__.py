"""Example itr_engine plug-ins: ArUco-marker perception and a colour-first policy."""

__all__: list[str] = []
