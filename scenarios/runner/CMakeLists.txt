# scenarios/runner
