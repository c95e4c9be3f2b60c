"""The one exception type users see. The CLI prints its message and exits non-zero."""


class EcosumoError(Exception):
    """Bad input or an impossible request: the message names the file/key and the fix."""


class InputError(EcosumoError):
    """A file or value that cannot be used, with where (file, line, key) and what to do."""

    def __init__(self, where: str, problem: str, fix: str | None = None) -> None:
        message = f"{where}: {problem}"
        if fix:
            message += f" ({fix})"
        super().__init__(message)
        self.where = where
        self.problem = problem
        self.fix = fix

    def __reduce__(self):
        # Rebuilt from its parts when it crosses from a worker process to the parent
        # (multiprocessing, Dask); the default would call __init__ with the message alone.
        return (type(self), (self.where, self.problem, self.fix))
