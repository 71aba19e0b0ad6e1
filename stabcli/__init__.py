"""stabcli: aircraft stability analysis from a YAML aircraft file.

Python use (notebooks)::

    from stabcli import load_aircraft, modes
    result = modes(load_aircraft("aircraft/747.yaml"))
    for m in result.modes:
        print(m.name, m.eigenvalue, m.period)
"""

__version__ = "0.1.0"
__all__ = ["__version__", "load_aircraft", "modes", "static_stability", "trim"]
_WHERE = {
    "modes": "analysis",
    "static_stability": "analysis",
    "load_aircraft": "model.aircraft",
    "trim": "trimming",
}


def __getattr__(name):  # imported on first use, so `stabcli --help` and `stabcli.core` stay light
    if name not in _WHERE:
        raise AttributeError(name)
    import importlib

    return getattr(importlib.import_module(f".{_WHERE[name]}", __name__), name)
