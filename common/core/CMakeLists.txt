# common/core
