//! Valve-controlled unsymmetrical cylinders, per chamber (MODEL.md section 3).
