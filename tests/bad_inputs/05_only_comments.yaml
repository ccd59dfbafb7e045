# an experiment that was never written

