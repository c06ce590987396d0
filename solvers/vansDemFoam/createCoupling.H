// The particles in LIGGGHTS and the coupling step (libcoupling)
particleCloud cloud(mesh, coupling);

// The stability limit of the explicit coupling in the DEM
responseTimeCheck responseTime(cloud);

// The progress line of the log, from the start of the time loop
progressMeter progress(runTime);
