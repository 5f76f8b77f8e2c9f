// Mindlin-Deresiewicz: all of the model is inline in the header (the pair loop's hot path).
#include "mindlinDeresiewicz.H"
