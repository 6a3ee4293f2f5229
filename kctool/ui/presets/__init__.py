"""The presets dock."""
