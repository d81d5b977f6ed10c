"""A stand-in for ``motionsim.models.lander`` used only by the web tests of the socket protocol.

It is a test double of the interface the web calls (SCENARIOS, DIFFICULTIES, bodies(), and a
LanderSession with set_input, set_mode, step, done, state, result, record, params), not a lander
model: a point falling at constant gravity with thrust, just enough to exercise pacing, inputs,
pause and verdicts without the real model.
"""

from types import SimpleNamespace

SCENARIOS = ("short", "long")
DIFFICULTIES = {"easy": 2.0, "normal": 1.3, "hard": 1.0}


def bodies():
    return ["moon"]


class LanderSession:
    record = None

    def __init__(self, scenario=None, seed=None, body=None, safety=1.3):
        self.params = SimpleNamespace(scenario=scenario, seed=seed, body=body or "moon", gravity_mps2=1.62, mass_kg=1.0,
                                      fuel_kg=100.0, max_thrust_n=4.0, altitude_m=30.0 if scenario != "long" else 300.0)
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

    def set_mode(self, mode):
        pass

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
        return {"t_s": self.t, "altitude_m": self.alt, "vspeed_mps": self.v, "range_m": self.x, "hspeed_mps": self.u,
                "fuel_kg": self.fuel, "throttle_v": self.inp[0], "throttle_h": self.inp[1]}

    def result(self):
        return {"outcome": "landed" if self.v > -3 else "crashed", "touchdown_speed_mps": abs(self.v), "score": 10.0,
                "steps": self.steps}
