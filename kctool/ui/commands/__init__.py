"""The command list: registry model, filter proxy and view."""
