"""highway-env's scenarios (highway, roundabout, intersection, racetrack) as driving worlds."""
