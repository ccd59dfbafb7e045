run: {integrator: euler}
