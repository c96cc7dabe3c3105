"""lighthouse: YAML scenes rendered headless with the classic lighting models of the lecture."""

__version__ = "0.1.0"
