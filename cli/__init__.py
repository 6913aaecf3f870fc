"""drlspec's command-line front end (installed as ``drlspec_cli``); all logic lives in drlspec."""
