# tests/mcap
