"""The one exception type for bad user input (files, keys, image contents)."""


class ToolkitError(Exception):
    """A user-facing error: the CLI prints its message as one line and exits 1.

    Messages must name the file, key or argument at fault, in one line.
    """
