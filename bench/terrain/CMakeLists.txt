# bench/terrain
