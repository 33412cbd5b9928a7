# filled in by the demos work
