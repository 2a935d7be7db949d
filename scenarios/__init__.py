"""Packaged data (see autoland_data)."""
