run: {dt_fraction: 0.5}
