# tests/terrain
