# Local runs (make run): all cores of this machine.
cores: all
scheduler: greedy
