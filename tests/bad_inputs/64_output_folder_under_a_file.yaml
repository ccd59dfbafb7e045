# A valid experiment; the driver passes --out as a folder inside an existing file.
name: tiny
scene:
  particles: {count: 120}
run: {duration: 2.5, warmup: 1, samples: 2, seed: 5, band: {snapshots: 20}}
