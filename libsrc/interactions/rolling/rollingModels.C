// Rolling models: inline in the header (the pair loop's hot path).
#include "rollingModels.H"
