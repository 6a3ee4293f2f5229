"""Hex views of datagrams."""
