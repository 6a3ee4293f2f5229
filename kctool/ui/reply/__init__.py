"""The reply panel."""
