# app: the bench (scenarios, world, simulation, controllers, judges, reports, CLI).
