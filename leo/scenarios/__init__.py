"""Teaching scenarios: the TOML format and the built-in lessons in ``builtin/``."""
