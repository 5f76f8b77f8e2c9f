// Run-time function objects, selected in system/controlDict as OpenFOAM does:
//
//     functions
//     {
//         phi    { type packingDensity;    writeControl runTime; writeInterval 1e-6; wallOffset 5 [um]; }
//         z      { type coordination;      writeControl timeStep; writeInterval 100; }
//         energy { type energy; }
//         zeta   { type cohesionRatio; }
//         contacts { type contactStatistics; }
//     }
//
// Each writes postProcessing/<name>/<startTime>/<name>.dat: `#` lines naming the object,
// its settings and the columns with their units, then one row per sample, the first at the
// start time. A restart opens a new <startTime> folder, so nothing earlier is overwritten
// (the restart's first row repeats the state the previous run wrote last).
//
// `format csv;` (in an entry, or beside the entries as the default of all) writes
// <name>.csv instead: comma-separated, one plain header row of the column names, the same
// numbers (for pandas and spreadsheets); `format dat;` is the default.
//
// Common keys: type; enabled (default yes); format dat | csv; writeControl timeStep | runTime (default
// timeStep) with writeInterval in steps (default 1) or simulated seconds (unit words
// allowed); a runTime sample is taken at the step nearest each multiple of the interval
// (t = 0 origin, as Time's runTime write control, so a restart keeps the grid).
// Region keys (packingDensity, coordination): wallOffset [m] (default 5 um), topOffset [m]
// (default wallOffset), surfaceQuantile (default 1), or a fixed `region { min (..); max (..); }`.
//
// Columns:
//   packingDensity     phi [-], solidVolume [m^3], regionVolume [m^3], regionTop [m]
//   coordination       z [-], N (particles in region), then z_<a>-<b> [-] for all species a, b
//   energy             Ktrans, Krot, Ug [J per particle], K/Ug [-]
//   cohesionRatio      zeta [-] (net |F_LJ| per particle / <m g>), zetaPairSum [-],
//                      <|F_LJ|> [N], <m g> [N], bonded (particles with F_LJ != 0)
//   contactStatistics  contacts, wallContacts, slidingFraction [-] (of all contacts),
//                      maxOverlap/R [-] (the last step's)
//   settleControl      K/Ug [-], belowSince [s] (start of the current run of samples with
//                      K/U_g below `KUgBelow`, NaN while above), settled [0/1]
//
// settleControl (OpenFOAM's runTimeControl for a pile): when K/U_g has stayed below
// `KUgBelow` (default 1e-4) at every sample for `duration` simulated seconds (default 0.5 ms),
// and t >= `minTime` (default 0), it asks the solver to write the current time and stop; the
// log and the .dat header give the settling time, the start of that run of samples (the
// endTime of controlDict stays the cap). After a restart the run of samples starts afresh
// (conservative: a restart never stops earlier than an uninterrupted run).
#pragma once

#include "functionObject.H"
#include "functionObjectList.H"
#include "functionObjectTable.H"
