"""User-facing errors: the CLI prints their message as one line and exits non-zero, without a traceback."""


class UserError(Exception):
    """A problem with the user's input (config, map, dataset, checkpoint, name) that they can fix."""
