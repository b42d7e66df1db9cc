"""Compile generated CasADi C code to a shared library, once per study (rule build_solver)."""

from __future__ import annotations

import os
import tempfile
from collections.abc import Callable
from pathlib import Path

from ..base.runtime import write_atomic


def compile_c(write_c: Callable[[str], None], library: str | os.PathLike,
              compiler: str | None = None, flags: str = "-O1") -> None:
    """Call ``write_c(name)`` in a scratch folder, compile ``name`` and move it to ``library``.

    ``write_c`` writes the C file ``name`` into the working directory (CasADi's code generators
    write there). The compiler is ``compiler``, else ``$CC``, else gcc.
    """
    import subprocess  # here, not at the top: every ILC job imports this module, none compiles

    with tempfile.TemporaryDirectory() as tmp:
        c_file = "code.c"
        cwd = os.getcwd()
        os.chdir(tmp)
        try:
            write_c(c_file)
        finally:
            os.chdir(cwd)
        out = Path(tmp) / Path(library).name
        cc = compiler or os.environ.get("CC", "gcc")
        subprocess.run([cc, *flags.split(), "-fPIC", "-shared", str(Path(tmp) / c_file), "-o",
                        str(out)], check=True)
        write_atomic(library, out.read_bytes())
