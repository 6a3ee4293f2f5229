"""The built-in controller simulator: a sans-I/O core and a thin UDP server around it.

In-process, on free ports, with a given map::

    from kctool.sim import SimConfig, SimServer
    with SimServer(SimConfig(map_path="site.xmap", ready=True), ports=[0, 0]) as server:
        host, port = server.addresses[0]
        ...                                   # talk UDP 2.0 to it
        server.set_faults(drop=50)            # or server.control("drop 50")
        with server.locked() as sim:          # direct access to the core
            sim.set_blocked(True)

Sans-I/O (tests drive the clock)::

    sim = Simulator(SimConfig(ready=True))
    out = sim.receive_datagram(data, addr, now)
    out += sim.handle_timer(now + 1.0)
"""

from kctool.sim.config import SimConfig
from kctool.sim.control import execute as control
from kctool.sim.core import Simulator
from kctool.sim.faults import FaultConfig
from kctool.sim.outgoing import Outgoing
from kctool.sim.server import SimServer, start_fleet
from kctool.sim.sitemap import SiteView
from kctool.sim.variables import VariableTable

__all__ = ["FaultConfig", "Outgoing", "SimConfig", "SimServer", "Simulator", "SiteView", "VariableTable",
           "control", "start_fleet"]
