# filled in by the plugins work
