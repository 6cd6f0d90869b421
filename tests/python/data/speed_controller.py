"""A PI speed controller as an FMU (built with pythonfmu): it commands the top-drive speed so
that the measured bit speed follows a setpoint, on top of the setpoint as feedforward."""

from pythonfmu import Fmi2Causality, Fmi2Slave, Fmi2Variability, Real


class SpeedController(Fmi2Slave):
    author = "drillstring tests"
    description = "PI bit-speed controller commanding top_drive_speed"

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.setpoint = 6.283185307179586
        self.kp = 0.3
        self.ki = 0.2
        self.bit_speed = 0.0
        self.command = self.setpoint
        self.integral = 0.0
        self.register_variable(
            Real("setpoint", causality=Fmi2Causality.parameter, variability=Fmi2Variability.fixed)
        )
        self.register_variable(
            Real("kp", causality=Fmi2Causality.parameter, variability=Fmi2Variability.fixed)
        )
        self.register_variable(
            Real("ki", causality=Fmi2Causality.parameter, variability=Fmi2Variability.fixed)
        )
        self.register_variable(Real("bit_speed", causality=Fmi2Causality.input))
        self.register_variable(Real("command", causality=Fmi2Causality.output))

    def do_step(self, current_time, step_size):
        error = self.setpoint - self.bit_speed
        self.integral += error * step_size
        self.command = max(0.0, self.setpoint + self.kp * error + self.ki * self.integral)
        return True
