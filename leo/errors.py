"""The base of leo's exceptions, so a caller can catch everything leo refuses in one clause."""


class LeoError(Exception):
    """Base class of the errors raised by the leo package."""
