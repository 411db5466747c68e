# breach-bench (issue: timing and benchmark) is added here.
