"""SO(3) Jacobians, vectorised over rotation vectors ``(..., 3)`` → matrices ``(..., 3, 3)``.

With ``Φ = φ^`` (the skew matrix, ``φ^ p = φ × p``) and ``θ = ‖φ‖``:

* ``left_jacobian(φ)``: ``J_l = I + (1 − cos θ)/θ² Φ + (θ − sin θ)/θ³ Φ²``,
  ``Exp(φ + δ) ≈ Exp(J_l δ) Exp(φ)``;
* ``right_jacobian(φ)``: ``J_r(φ) = J_l(−φ) = J_l(φ)ᵀ``, ``Exp(φ + δ) ≈ Exp(φ) Exp(J_r δ)``;
* ``left_jacobian_inv(φ)``, ``right_jacobian_inv(φ)``: their inverses (the derivatives of
  the logarithm map), accurate for ``θ ≤ π``, singular at ``θ = 2π``.

float32 in gives float32 out; ``ValueError`` for NaN/infinity, naming the element. The
formulas (with their series near ``θ = 0``) are in the Rust core (``quatkit::so3``); this
module only re-exports them.
"""

from ._core import so3_left_jacobian as left_jacobian
from ._core import so3_left_jacobian_inv as left_jacobian_inv
from ._core import so3_right_jacobian as right_jacobian
from ._core import so3_right_jacobian_inv as right_jacobian_inv

__all__ = ["left_jacobian", "right_jacobian", "left_jacobian_inv", "right_jacobian_inv"]
