"""The connection bar and what it needs: profiles, endpoints, the status light, the doctor.

- `profiles`: `ProfileStore` — the user's profiles (site / vehicle) in the declared settings;
- `bar`: `ConnectionBar` — the widget in the main window's top toolbar;
- `endpoints`: `EndpointsDialog` — host:port per command group, split-units preset;
- `doctor`: `ConnectionDoctor` (checks + probe) and `DoctorDialog`;
- `network`: this machine's IPv4 addresses via QNetworkInterface.
"""

from kctool.ui.connection.bar import AMBER, GOOD, IDLE, RED, ConnectionBar, parse_auth
from kctool.ui.connection.doctor import Check, ConnectionDoctor, DoctorDialog
from kctool.ui.connection.profiles import SIMULATOR_KEY, ProfileStore, profile_key, simulator_profile

__all__ = ["AMBER", "GOOD", "IDLE", "RED", "SIMULATOR_KEY", "Check", "ConnectionBar", "ConnectionDoctor",
           "DoctorDialog", "ProfileStore", "parse_auth", "profile_key", "simulator_profile"]
