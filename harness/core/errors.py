"""The project's own error type: a user-facing problem with a one-line message naming the fix."""


class SumodriveError(Exception):
    """Bad input or an unusable environment. The CLI prints ``error: <message>`` and exits 2."""
