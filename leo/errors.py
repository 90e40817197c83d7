"""The base of leo's exceptions, so a caller can catch everything leo refuses in one clause."""


class LeoError(Exception):
    """Base class of the errors raised by the leo package."""


class UsageError(LeoError):
    """Bad input from the user (an argument, a path): refused before anything runs (exit 2).

    The message names the argument or file and says why.
    """
