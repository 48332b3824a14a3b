"""The one exception type for bad user input (files, keys, image contents)."""


class ToolkitError(Exception):
    """A user-facing error: the CLI prints its message as one line and exits 1.

    Messages must name the file, key or argument at fault, in one line.
    """


def load_json_file(path):
    """The parsed JSON of a file; ToolkitError (naming the file) when it is missing or not JSON."""
    import json
    import os

    path = os.fspath(path)
    if not os.path.isfile(path):
        raise ToolkitError(f"{path}: file not found")
    try:
        with open(path, encoding="utf-8") as f:
            return json.load(f)
    except (UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise ToolkitError(f"{path}: not valid JSON ({exc})") from None

