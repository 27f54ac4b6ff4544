"""``jupyter-book``, without the seconds its start-up loses to an unused URL grammar.

``make book`` runs this instead of the ``jupyter-book`` command; the arguments are the
same (``python scripts/build_book.py build . -W -n --keep-going``).

Jupyter Book imports ``jsonschema`` to validate ``_config.yml``, and ``jsonschema``
imports the optional ``rfc3987_syntax`` (installed as a dependency of Jupyter's
servers) to check the ``"iri"`` string format: that module compiles some forty Lark
grammars at import, 2 to 7 seconds on this machine, on every build. Neither Jupyter
Book's schema nor nbformat's uses that format, and ``jsonschema`` treats the module as
optional (an ``ImportError`` leaves the format unchecked), so it is kept out of this
process. The page kernels are other processes and are not affected.
"""

from __future__ import annotations

import sys

if __name__ == "__main__":
    sys.modules.setdefault("rfc3987_syntax", None)  # `import rfc3987_syntax` raises ImportError
    from jupyter_book.cli.main import main

    sys.argv[0] = "jupyter-book"
    sys.exit(main())
