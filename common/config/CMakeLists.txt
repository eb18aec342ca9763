# common/config
