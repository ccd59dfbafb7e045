outputs:
  results: ../results.h5
