# The paper's parameters, spelled out (docs/policy-file.md): the same as no policy file.
priority:        # p = battery * b + completed * c + overtime * t + trust * tau (integers)
  battery: 60    # per unit of b = 1 / max(charge hours left, 1/60)
  completed: 20  # per station completed
  overtime: 5    # per second in the yard beyond the mean circuit time
  trust: 1       # per point of trust (0..10)
planning:
  horizon: 250   # ticks a path may look ahead, 1..255
  wait_slack: 64 # ticks of waiting a path may add to its free-road time, 0..horizon
