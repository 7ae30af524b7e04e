environment: {depth: -1, rho: heavy}
bodies: []
