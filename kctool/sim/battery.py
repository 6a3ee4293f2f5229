"""A simple battery: drains while driving (more) and idling (less), charges on a charge point."""

from __future__ import annotations

from dataclasses import dataclass

#: Level change per simulated second (level is 0..1).
DRAIN_DRIVING = 0.0005  # 3 % a minute while driving
DRAIN_IDLE = 0.00002
CHARGE_RATE = 0.002  # 12 % a minute on a charge point
NOMINAL_VOLTAGE = 48.0
IDLE_CURRENT = -2.0  # A, standing, not charging


@dataclass
class Battery:
    level: float = 0.9
    charging: bool = False
    current: float = IDLE_CURRENT

    def update(self, dt: float, *, driving: bool, on_charger: bool) -> None:
        self.charging = on_charger and not driving and self.level < 1.0
        if self.charging:
            self.level = min(1.0, self.level + CHARGE_RATE * dt)
            self.current = 30.0
        elif driving:
            self.level = max(0.0, self.level - DRAIN_DRIVING * dt)
            self.current = -15.0
        else:
            self.level = max(0.0, self.level - DRAIN_IDLE * dt)
            self.current = IDLE_CURRENT

    def stand(self, dt: float, *, on_charger: bool) -> bool:
        """`update` for a vehicle standing still; True if more than the level changed
        (charging started or stopped, the current changed)."""
        if on_charger or self.charging or self.current != IDLE_CURRENT:
            before = (self.charging, self.current)
            self.update(dt, driving=False, on_charger=on_charger)
            return (self.charging, self.current) != before
        self.level = max(0.0, self.level - DRAIN_IDLE * dt)
        return False

    @property
    def full(self) -> bool:
        return self.level >= 1.0

    @property
    def voltage(self) -> float:
        """Rises with the level: 44 V empty, 54 V full; the spec signs it with the current."""
        return 44.0 + 10.0 * self.level

    @property
    def charge_state(self) -> int:
        """0xAF BatteryStatusInfo: 0 discharging, 1 charging, 2 full (on the charger)."""
        if self.charging:
            return 1
        return 2 if self.full and self.current >= 0 else 0
