"""Sphinx extension: the kernels that execute the book's notebooks talk to the
build over encrypted sockets.

jupyter_client provisions CurveZMQ keys for a kernel when its manager's
``transport_encryption`` policy is ``"auto"`` and the kernelspec declares
``"curve"`` in ``metadata.supported_encryption`` (ipykernel's does); its
default policy is ``"disabled"``, and every kernel then logs "Kernel is
running over TCP without encryption" into the build log.  myst-nb creates
the kernel managers without a configuration object, so the policy is set
here as the default of the class, before any notebook is executed.  Where
libzmq has no CURVE support the policy stays ``"disabled"``.
"""
from __future__ import annotations

import zmq
from jupyter_client.manager import KernelManager


def use_encrypted_transport() -> None:
    """Make ``"auto"`` the default encryption policy of every kernel manager
    (where libzmq supports CURVE); also called in the workers of
    ``cuspidal_execute``."""
    if zmq.has("curve"):
        KernelManager.transport_encryption.default_value = "auto"


def setup(app):
    use_encrypted_transport()
    return {"parallel_read_safe": True, "parallel_write_safe": True}
