"""The sand-map car on SUMO road networks: the env, its scenarios, road raster and traffic."""

from traffic_dqn.sumo_env.scenario import SumoError

#: errors that are the user's to fix (a broken network, SUMO failing on it); the CLI prints them
#: as one line instead of a traceback
USER_ERRORS = (SumoError,)
