//! The physical parameters of the 3-RPR robot (PAPER.md section 6, Tables 1 and 4).

use optbench_core::{Error, Result};
use serde::{Deserialize, Serialize};

/// Geometry, masses, inertias and the external load of one 3-RPR model.
///
/// The controller's nominal model is [`RobotParams::nominal`], the simulated plant is
/// [`RobotParams::paper_true`] (Table 4); `Default` is the nominal model. Masses and
/// inertias of the legs follow from Table 1 (link: aluminium rod, 10 mm diameter, 0.2 m,
/// 2770 kg/m^3; cylinder: tube 14/16 mm, 0.2 m, 2770 kg/m^3).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct RobotParams {
    /// Side of the base triangle A_1 A_2 A_3, m. Default 0.66 (Table 1).
    pub base_side: f64,
    /// Side of the platform triangle C_1 C_2 C_3, m. Default 0.1 (Table 1).
    pub platform_side: f64,
    /// Centroid of the base triangle in the fixed frame, m. Default (0.05, 0.05)
    /// **\[reconstruction\]**: the paper does not place the frame; this centres the
    /// 10 cm working box in the workspace.
    pub base_center: [f64; 2],
    /// Length l of the rigid intermediate link B_i C_i, m; leg length = l + rho. Default 0.2.
    pub link_length: f64,
    /// Distance l_p from the leg's moving end to the link's centre of mass, m, used as
    /// `l_p + rho` from the base joint. Default 0.1 = l/2 **\[reconstruction\]**.
    pub link_com: f64,
    /// Mass m_a of the link, kg. Default 0.04351 (pi 0.005^2 0.2 2770).
    pub link_mass: f64,
    /// Inertia I_p of the link about its centre, kg m^2. Default 1.450e-4 (m_a l^2 / 12).
    pub link_inertia: f64,
    /// Inertia I_C of the cylinder about the base joint A_i, kg m^2. Default 3.481e-4
    /// (m_cyl L^2 / 3 with m_cyl = 0.02611 kg, L = 0.2 m).
    pub cylinder_inertia: f64,
    /// Platform mass m_p, kg. Default 0.2 (nominal; 0.5 in the plant, Table 4).
    pub platform_mass: f64,
    /// Platform inertia I_e about its centroid, kg m^2. Default 8.33e-5 (nominal;
    /// 2.083e-4 in the plant, Table 4).
    pub platform_inertia: f64,
    /// External load (F_x N, F_y N, M_z N m) on the platform. Default (0, 0, 0) (nominal;
    /// (10, 2, 0) in the plant, Table 4).
    pub external_force: [f64; 3],
}

impl Default for RobotParams {
    fn default() -> Self {
        RobotParams::nominal()
    }
}

impl RobotParams {
    /// The controller's model: Tables 1 and 4, "controller" column.
    pub fn nominal() -> Self {
        RobotParams {
            base_side: 0.66,
            platform_side: 0.1,
            base_center: [0.05, 0.05],
            link_length: 0.2,
            link_com: 0.1,
            link_mass: 0.04351,
            link_inertia: 1.450e-4,
            cylinder_inertia: 3.481e-4,
            platform_mass: 0.2,
            platform_inertia: 8.33e-5,
            external_force: [0.0, 0.0, 0.0],
        }
    }

    /// The simulated plant: Table 4, "plant" column (heavier platform, 10 N and 2 N load).
    pub fn paper_true() -> Self {
        RobotParams {
            platform_mass: 0.5,
            platform_inertia: 2.083e-4,
            external_force: [10.0, 2.0, 0.0],
            ..RobotParams::nominal()
        }
    }

    /// Checks every invariant; `prefix` names the parameter block in errors
    /// (`"plant"` gives keys such as `plant.platform_mass`).
    pub fn check(&self, prefix: &str) -> Result<()> {
        let positive = [
            ("base_side", self.base_side),
            ("platform_side", self.platform_side),
            ("link_length", self.link_length),
            ("link_mass", self.link_mass),
            ("platform_mass", self.platform_mass),
            ("platform_inertia", self.platform_inertia),
        ];
        for (key, v) in positive {
            if !(v.is_finite() && v > 0.0) {
                return Err(Error::param(
                    &format!("{prefix}.{key}"),
                    v,
                    "a finite number > 0",
                ));
            }
        }
        let non_negative = [
            ("link_com", self.link_com),
            ("link_inertia", self.link_inertia),
            ("cylinder_inertia", self.cylinder_inertia),
        ];
        for (key, v) in non_negative {
            if !(v.is_finite() && v >= 0.0) {
                return Err(Error::param(
                    &format!("{prefix}.{key}"),
                    v,
                    "a finite number >= 0",
                ));
            }
        }
        for (key, vs) in [
            ("base_center", &self.base_center[..]),
            ("external_force", &self.external_force[..]),
        ] {
            if vs.iter().any(|v| !v.is_finite()) {
                return Err(Error::param(
                    &format!("{prefix}.{key}"),
                    format!("{vs:?}"),
                    "finite numbers",
                ));
            }
        }
        if self.platform_side >= self.base_side {
            return Err(Error::param(
                &format!("{prefix}.platform_side"),
                self.platform_side,
                "smaller than base_side",
            ));
        }
        Ok(())
    }
}
