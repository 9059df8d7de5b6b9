"""The co-simulation core's two errors: a system that cannot be read or wired
(`SSPError`, from the SSP reader and the master's set-up) and a run the FMUs refused
(`SimulationError`); each message names the component and variable at fault."""


class SSPError(Exception):
    """An SSP that cannot be run: the message names the component / variable at fault."""


class SimulationError(RuntimeError):
    """An FMU call that failed during a run: the message has the FMU's own log."""
