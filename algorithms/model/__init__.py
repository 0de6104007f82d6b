"""The neutral model: the B-rep, its checks, surfaces, face signatures, function classes
and draughting history."""
