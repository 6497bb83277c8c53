"""Monte Carlo dispersion and parameter-sweep campaigns of the reference mission (see
campaign/README.md): config (the campaign file), sampling, engines (engine_fmpy: cosim's master
over fmpy; engine_rust: mission-runner), rows, running (serial or dask), results, plots,
provenance; run_campaign.py and summarize.py are the command lines."""
