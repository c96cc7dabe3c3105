"""Passes and the frame that runs them; a Session holds the GPU state of one run.

This package's name is also the API's function: ``lighthouse.render(scene)`` (lighthouse/api.py)
must work whether or not this package has been imported (which makes ``lighthouse.render`` the
package), so the package is callable and forwards the call to the API.
"""

import sys
import types

from lighthouse.render.session import Session


class _CallableModule(types.ModuleType):
    def __call__(self, *args, **kwargs):
        from lighthouse.api import render

        return render(*args, **kwargs)


sys.modules[__name__].__class__ = _CallableModule

__all__ = ["Session"]
