"""The client session, sans-I/O: sequence numbers, matching, pacing, retries, subscriptions."""

from kctool.session.core import Session
from kctool.session.profile import ConnectionProfile, Endpoint

__all__ = ["Session", "ConnectionProfile", "Endpoint"]
