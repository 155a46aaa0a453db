"""Sphinx configuration of quatkit's HTML reference (``make docs``).

The API pages are autodoc of the installed package (the Rust extension's docstrings and
signatures); the tutorial is the lecture walk-through, run at build time (``quatkit.demo``),
with the figures it draws; the guide pages run their examples at build time
(``quatkit-run``, in ``_ext/quatkit_docs.py``). Every cross-reference must resolve
(``nitpicky``) and every export of ``quatkit`` must be documented (the export check, also in
``_ext``); ``make docs`` turns any warning into an error.
"""

import io
import pathlib
import sys

import quatkit
from quatkit import demo

sys.path.insert(0, str(pathlib.Path(__file__).parent / "_ext"))

project = "quatkit"
author = "the quatkit authors"
release = version = quatkit.__version__
extensions = ["sphinx.ext.autodoc", "numpydoc", "quatkit_docs"]
numpydoc_show_class_members = False
numpydoc_validation_checks: set[str] = set()
autodoc_default_options = {"members": True, "undoc-members": False}
autodoc_typehints = "none"
exclude_patterns = ["_build", "_generated/*.txt", "_ext"]
html_theme = "alabaster"
html_static_path: list[str] = []
# Every cross-reference must resolve, except to the types of NumPy, matplotlib and the
# standard library: the build is offline, so it has no intersphinx inventories of theirs.
nitpicky = True
nitpick_ignore_regex = [(r"py:.*", r"(numpy|np|npt|matplotlib|os|pathlib|typing|collections\.abc)(\..*)?")]
# The export check (``_ext/quatkit_docs.py``): besides ``quatkit.__all__`` (and the
# ``__all__`` of the submodules it exports), the ``__all__`` of these modules.
quatkit_documented_modules = ["quatkit.plot"]

# The lecture walk-through and its figures, computed now by the installed quatkit.
_here = pathlib.Path(__file__).parent
_gen = _here / "_generated"
_gen.mkdir(exist_ok=True)
_out = io.StringIO()
if demo.run(out=_out, figures_dir=_gen) != 0:
    raise RuntimeError("quatkit demo failed: the lecture's claims do not hold")
(_gen / "demo.txt").write_text(_out.getvalue())


def _literal_signature(app, what, name, obj, options, lines):
    """A docstring that opens with its call signature and text on the same line
    (``Rotation(quat, *, scalar_first=True): the same as …``) gets the signature as a literal,
    so that its ``*`` is not read as emphasis."""
    if lines and "(" in lines[0] and not lines[0].startswith("``"):
        head, sep, rest = lines[0].partition("): ")
        if sep and head.split("(", 1)[0].isidentifier():
            lines[0] = f"``{head})``: {rest}"


def setup(app):
    app.connect("autodoc-process-docstring", _literal_signature, priority=100)  # before numpydoc
