//! The smallest fmi-export FMU: dx/dt = −k x, co-simulation by explicit Euler (the crate's own
//! Dahlquist test model).

use fmi::fmi3::{Fmi3Error, Fmi3Res};
use fmi_export::FmuModel;
use fmi_export::fmi3::{CSDoStepResult, Context, DefaultLoggingCategory, UserModel};

/// dx/dt = −k x.
#[derive(FmuModel, Default, Debug)]
#[model(model_exchange = false, co_simulation = true, user_model = false)]
pub struct Dahlquist {
    /// The state.
    #[variable(causality = Output, variability = Continuous, start = 1.0, initial = Exact)]
    x: f64,
    /// Its derivative.
    #[variable(causality = Local, variability = Continuous, derivative = x, initial = Calculated)]
    der_x: f64,
    /// The rate constant.
    #[variable(causality = Parameter, variability = Fixed, start = 1.0, initial = Exact)]
    k: f64,
}

impl UserModel for Dahlquist {
    type LoggingCategory = DefaultLoggingCategory;

    fn calculate_values(&mut self, _context: &dyn Context<Self>) -> Result<Fmi3Res, Fmi3Error> {
        self.der_x = -self.k * self.x;
        Ok(Fmi3Res::OK)
    }

    fn do_step(
        &mut self,
        context: &mut dyn Context<Self>,
        current_communication_point: f64,
        communication_step_size: f64,
        _no_set_fmu_state_prior_to_current_point: bool,
    ) -> Result<CSDoStepResult, Fmi3Error> {
        context.set_time(current_communication_point);
        self.calculate_values(context)?;
        self.x += self.der_x * communication_step_size;
        let last_time = current_communication_point + communication_step_size;
        context.set_time(last_time);
        Ok(CSDoStepResult::completed(last_time))
    }
}

fmi_export::export_fmu!(Dahlquist);
