run:
  duration: .inf
