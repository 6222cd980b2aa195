"""Routers, one per resource, mounted under ``/v1`` (health and metrics unversioned)."""
