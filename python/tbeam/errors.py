"""The errors tbeam raises (the C++ library's kinds, docs/python.md).

* InputError (a ValueError): a value is missing, of the wrong type or out of
  range; ``.key`` names it as ``tbeam`` exit code 2 does ("load.v", "x1",
  "history.w").
* NumericalError (a RuntimeError): no (unique) answer there - a singular
  stiffness matrix, an integrator that gave up - with its context.
* CannotJudge (a NumericalError): well-formed input that holds too little to
  judge (a history shorter than one load period).
* IoError (an OSError): a file could not be read or written; ``.filename``.
"""


class InputError(ValueError):
    def __init__(self, message, key=""):
        super().__init__(message)
        self.key = key


class NumericalError(RuntimeError):
    pass


class CannotJudge(NumericalError):
    pass


class IoError(OSError):
    def __init__(self, message, filename=""):
        super().__init__(message)
        self.filename = filename

    def __str__(self):
        return self.args[0]
