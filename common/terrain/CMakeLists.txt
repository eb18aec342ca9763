# common/terrain
