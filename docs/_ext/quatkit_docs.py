"""Sphinx helpers for quatkit's HTML reference (``make docs``), one hook each.

* ``quatkit-run``: a directive that runs its Python code when the page is built (one
  namespace a page, in the order of the page) and shows the code with what it printed, so
  the numbers in the prose pages are computed by the installed quatkit. An exception is a
  build error (``make docs`` runs ``sphinx -W``).
* The export check: every public name of ``quatkit`` (``quatkit.__all__``) and of the
  submodules the reference documents (their ``__all__``) must be documented somewhere in the
  site (an object of Sphinx's Python domain); a missing one is a warning, so ``-W`` fails
  the build and a new export cannot go out undocumented.
"""

from __future__ import annotations

import contextlib
import importlib
import io
import traceback
import warnings

from docutils import nodes
from sphinx.util import logging
from sphinx.util.docutils import SphinxDirective

logger = logging.getLogger(__name__)


class RunDirective(SphinxDirective):
    """Runs its content (Python) and shows it, with what it printed below (warnings too)."""

    has_content = True

    def run(self) -> list[nodes.Node]:
        code = "\n".join(self.content)
        namespace = self.env.temp_data.setdefault("quatkit_run_namespace", {"__name__": "__quatkit_docs__"})
        out = io.StringIO()
        try:
            with contextlib.redirect_stdout(out), warnings.catch_warnings(record=True) as caught:
                warnings.simplefilter("always")
                exec(compile(code, f"<{self.env.docname}:{self.lineno}>", "exec"), namespace)  # noqa: S102
        except Exception:  # noqa: BLE001  (a build error, with the traceback)
            raise self.error(f"quatkit-run: the code raised\n{traceback.format_exc()}") from None
        for w in caught:
            out.write(f"{w.category.__name__}: {w.message}\n")
        result: list[nodes.Node] = [nodes.literal_block(code, code, language="python")]
        printed = out.getvalue().rstrip("\n")
        if printed:
            result.append(nodes.literal_block(printed, printed, language="none", classes=["quatkit-output"]))
        return result


def _check_exports(app, env) -> None:
    """Warns for every name of ``quatkit.__all__`` (and of each documented submodule's
    ``__all__``) that no page documents."""
    py = env.get_domain("py")
    objects = {name for name, *_ in py.get_objects()}
    package = importlib.import_module("quatkit")
    missing: list[str] = []
    for name in package.__all__:
        if name.startswith("__"):
            continue
        full = f"quatkit.{name}"
        if full not in objects:
            missing.append(full)
            continue
        member = getattr(package, name)
        if getattr(member, "__name__", None) == full:  # a submodule: its own exports too
            missing += [f"{full}.{n}" for n in getattr(member, "__all__", []) if f"{full}.{n}" not in objects]
    for module in app.config.quatkit_documented_modules:
        mod = importlib.import_module(module)
        if module not in objects:
            missing.append(module)
        missing += [f"{module}.{n}" for n in getattr(mod, "__all__", []) if f"{module}.{n}" not in objects]
    if missing:
        logger.warning("quatkit exports documented on no page (add them to docs/api.rst): %s",
                       ", ".join(sorted(set(missing))))


def setup(app):
    app.add_config_value("quatkit_documented_modules", [], "env")
    app.add_directive("quatkit-run", RunDirective)
    app.connect("env-check-consistency", _check_exports)
    return {"parallel_read_safe": False, "parallel_write_safe": True}
