"""kctool: test and commissioning tool for Kecong MRC-series vehicle controllers (UDP 2.0)."""

__version__ = "0.1.0"
