"""The vehicle status strip under the connection bar."""
