"""A stand-in for ``motionsim.models.lander`` used only by the web tests of the socket protocol.

It is a test double of the session interface (set_input, step, state, done, result), not a
lander model: a point falling at constant gravity with thrust, just enough to exercise pacing,
inputs, pause and verdicts without the real model.
"""

SCENARIOS = ("short", "long")
DIFFICULTIES = ("easy", "hard")


class LanderSession:
    def __init__(self, scenario=None, seed=None, body=None, difficulty=None):
        self.alt = 30.0 if scenario != "long" else 300.0
        self.v = -2.0
        self.x = 10.0
        self.u = 0.0
        self.t = 0.0
        self.fuel = 100.0
        self.inp = (0.0, 0.0)
        self.done = False
        self.steps = 0

    def set_input(self, vertical, horizontal):
        self.inp = (vertical, horizontal)

    def step(self):
        dt = 0.01
        a = -1.62 + (4.0 * self.inp[0] if self.fuel > 0 else 0.0)
        self.fuel = max(0.0, self.fuel - self.inp[0] * dt)
        self.v += a * dt
        self.alt += self.v * dt
        self.u += 0.5 * self.inp[1] * dt
        self.x += self.u * dt
        self.t += dt
        self.steps += 1
        if self.alt < 4.0:
            self.done = True

    def state(self):
        return {"t": self.t, "altitude_m": self.alt, "vspeed_mps": self.v, "range_m": self.x, "hspeed_mps": self.u,
                "fuel_kg": self.fuel, "throttle_v": self.inp[0], "throttle_h": self.inp[1]}

    def result(self):
        return {"outcome": "landed" if self.v > -3 else "crashed", "touchdown_speed_mps": abs(self.v), "score": 10.0,
                "steps": self.steps}
