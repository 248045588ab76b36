"""Optional dependencies: a clear error naming the pip extra that brings a missing one."""

from __future__ import annotations

import importlib

from .errors import QuantumError

#: module -> the extra of ``qfp`` that installs it
EXTRA_OF = {"cirq": "quantum", "qsimcirq": "quantum", "qiskit": "quantum", "qiskit_aer": "quantum",
            "braket.circuits": "quantum", "braket.devices": "quantum", "qdk": "quantum", "matplotlib": "viz"}


class MissingExtraError(QuantumError, ImportError):
    """An optional dependency is not installed; the message names the extra to install."""


def require(module: str, what: str):
    """Import ``module`` for ``what`` or raise MissingExtraError naming ``pip install 'qfp[EXTRA]'``."""
    try:
        return importlib.import_module(module)
    except ImportError as exc:
        extra = EXTRA_OF.get(module, "all")
        raise MissingExtraError(f"{what} needs {module}, which is not installed: pip install 'qfp[{extra}]' "
                                f"({exc})") from None
