"""The events dock: 0xAF abnormal events with their meanings from the registry."""
