# benchmarks land with the fit and render issues
