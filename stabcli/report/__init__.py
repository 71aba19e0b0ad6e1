"""The one place that formats: rich tables, JSON, CSV and Markdown from analysis results.

JSON keys follow docs/file-format.md exactly; all JSON values are SI (s, rad, 1/s).

A module per command's output (modes, static, check, sweep, simulate, derivatives) beside ``common``, what they
share. Every name of theirs is also ``stabcli.report.NAME``, imported when first asked for: a command imports only
the module of its own output.
"""

_MODULES = ("common", "modes", "static", "check", "sweep", "simulate", "derivatives")


def __getattr__(name: str):
    import importlib

    if not name.startswith("__"):
        for sub in _MODULES:
            module = importlib.import_module(f"{__name__}.{sub}")
            if name in vars(module):
                return vars(module)[name]
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
