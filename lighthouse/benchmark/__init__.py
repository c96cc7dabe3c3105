"""``lighthouse bench``: every method's cost charted against its error, and the table that lets
``detail: auto`` model no more than a scene needs."""
