name: ../../etc
