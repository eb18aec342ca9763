# common/mcap
