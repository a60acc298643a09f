//! The caption of every plot: what to read from it. The report prints it under the plot; a test
//! below checks that every plot of the registry has one.

/// Each plot's output stem and its caption.
const CAPTIONS: &[(&str, &str)] = &[
    (
        "fig3",
        "The fitted curves C_l, C_d (left) and C_m (right, on its own scale: it sets phi0 and with \
         it every linear verdict) that the linear model uses, over the tabulated averages (points, \
         with their 95 % intervals, which for C_m are mostly smaller than the points themselves) \
         they were fitted to.",
    ),
    (
        "fig4",
        "The equilibrium rivulet angle phi0 at each wind speed; where the curve is missing there \
         is no single statically stable equilibrium.",
    ),
    (
        "fig5",
        "Lambda over (U, R_c), light damping: red is unstable, blue stable, each sign on a \
         logarithmic scale of its own (the colour bar's ticks say where each saturates). The black line is the stability boundary Lambda = 0, the dashed green \
         line delta = 0.9, the purple marks at the frame's top and bottom (a triangle and a \
         short dashed stub each) the paper's boundaries; grey has no rivulet equilibrium. Near \
         11.85 m/s the boundary and delta = 0.9 fall on one another (the leading mode changes \
         character across the boundary), drawn as one black-and-green line.",
    ),
    (
        "fig5_cuts",
        "Lambda against U at three characteristic radii, light damping (top), and its change from \
         R_c = 0 (bottom), where the three lines that lie on one another above come apart: how far \
         R_c moves Lambda where the map shows no difference (the findings give the largest change).",
    ),
    (
        "fig6",
        "Contour lines of Lambda (blue below zero, red above, each level of a sign its own width, \
         thicker further from zero; black at zero) and of delta (dashed \
         green: 0.9 dark, 0.5 light) over (U, R_c), light damping: a vertical line is a level that \
         does not depend on R_c. Where the levels crowd into a few pixels (Lambda falls from its \
         peak to below zero within a few grid speeds, near 11.8 m/s: Fig. 5's cuts) they lie on \
         one another and no line is labelled, since a label there would cover its neighbours; \
         the key names every level drawn. There delta = 0.5 and 0.9 coincide with the boundary \
         too (the leading mode changes character across it), so the two delta lines cannot be \
         told apart at that speed; nor can Lambda = 0.02 be seen at 10.95 m/s, where it lies \
         under delta = 0.9. The paper's boundaries are the purple marks at the frame's top and \
         bottom.",
    ),
    (
        "fig6_delta",
        "delta, the rivulet's share of the leading mode, light damping, with the boundary Lambda \
         = 0 (black) and the threshold delta = 0.9 (dashed green): an unstable point below the \
         threshold would be a cable mode.",
    ),
    (
        "fig7",
        "Lambda and delta against U in the paper's two narrow ranges, one line per R_c (where the \
         lines of the radii coincide, the last drawn shows), with the thresholds Lambda = 0 and \
         delta = 0.9 dashed: the paper finds Lambda > 0 with delta < 0.9 (an unstable cable mode) \
         in both; read the sign of Lambda and the level of delta.",
    ),
    (
        "fig8",
        "The linear history at 9.254 m/s from phi - phi0 = 0.1 rad, the cable at its \
         equilibrium: the first 30 s on the left, the whole record's magnitudes on a log axis on the right (|X - X0| beside |Y - Y0|: the leading mode may \
         live in either), with the line A e^(Lambda omega t) at the leading eigenvalue's rate \
         (a component led by another mode, or still settling, departs from it). The paper finds \
         growth.",
    ),
    (
        "fig9",
        "The linear history at 12.605 m/s from phi - phi0 = 0.1 rad, laid out as Fig. 8. The \
         leading mode is the along-wind X mode (delta 0.08), so |X - X0| falls at the envelope's \
         rate (the envelope starts at Y's first maximum, hence its key names Y; its rate \
         Lambda omega is every coordinate's slowest), while |Y - Y0| and the rivulet, led by \
         faster-decaying modes, fall faster and end below it. The paper finds growth.",
    ),
    (
        "fig10",
        "The linear history at 12.68 m/s, laid out as Fig. 8, from X - X0 = Y - Y0 = 9 mm and \
         phi - phi0 = 0.1 rad (Fig. 9 starts from the rivulet alone, hence its tenfold smaller \
         displacements); as in Fig. 9 the leading mode is the X mode, whose rate |X - X0| \
         follows, and the envelope starts at Y's first maximum (hence its key names Y). The paper finds a growth of the rivulet angle \
         without oscillation.",
    ),
    (
        "fig11",
        "The linear history at 10.5 m/s, R_c = 0, from X - X0 = 7.2 mm, Y - Y0 = 9 mm and phi - \
         phi0 = 0.1 rad (as Figs 12 and 13), laid out as Fig. 8. The paper finds it stable.",
    ),
    (
        "fig12",
        "The linear history at 10.5 m/s, R_c = 5 mm, laid out as Fig. 8. The paper finds it \
         stable. Compare it with Fig. 11: R_c moves Lambda very little here, so the two look \
         alike (the findings give both Lambdas).",
    ),
    (
        "fig13",
        "The linear history at 10.5 m/s, R_c = 10 mm, laid out as Fig. 8. The paper finds an \
         unstable rivulet mode. Compare it with Figs 11 and 12: whether R_c changes the verdict \
         is the question, and the findings give Lambda and delta at each R_c.",
    ),
    (
        "fig14",
        "Lambda over (U, R_c), heavy damping, drawn as Fig. 5 (the paper states no boundary \
         speeds for it). The dashed green delta = 0.9 is drawn where delta reaches it; in the \
         published run it stays below (0.89 at most on the cuts, fig14_cuts.csv), so there is none.",
    ),
    (
        "fig14_cuts",
        "Lambda against U at three characteristic radii, heavy damping (top), and its change from \
         R_c = 0 (bottom), drawn as the light-damping cuts.",
    ),
    (
        "fig15",
        "Contour lines of Lambda and delta over (U, R_c), heavy damping, drawn as Fig. 6 (each \
         delta level drawn where delta reaches it; the key lists the levels drawn). Where the \
         levels crowd into a few pixels no line is labelled: a label there would cover its \
         neighbours. The closed dashed delta = 0.5 tongue near 8.9-9.1 m/s is a band where the \
         runner-up mode, of delta about 0.4, leads by a narrow margin in Lambda; the jumps of \
         delta are at its edges, where the two modes change places (fig14_cuts.csv).",
    ),
    (
        "fig15_delta",
        "delta over (U, R_c), heavy damping, with the boundary Lambda = 0 (black); the threshold \
         delta = 0.9 would be dashed green, but in the published run delta stays below it (at \
         most 0.89 on the cuts, fig14_cuts.csv). The teal wedge near 8.8-9.1 m/s is where the \
         runner-up mode, of delta about 0.4, leads, as in Fig. 15.",
    ),
    (
        "fig17",
        "The cable's section with a rivulet of h_r = 0.1 at 45 degrees (the paper's Fig. 17; the \
         vortex figures use h_r = 0.2 at 40-60 degrees) as the conformal map draws it, at equal \
         aspect, the plain circle dashed: the pole and the zeros of the map's derivative must lie \
         inside the body.",
    ),
    (
        "fig18",
        "The two torque components on the fixed rivulet at 40 deg against time; the paper says M_1 \
         dominates.",
    ),
    (
        "fig19",
        "The upper separation point that the heuristic gives for each trailing point zeta_T and \
         rivulet angle phi.",
    ),
    (
        "fig20",
        "The fixed rivulet at 40 deg against t U / D: lift and drag above, the moment (a tenth \
         of their size) below; the grey start-up is left out of every average, and each band is \
         a coefficient's mean with its 95 % interval.",
    ),
    (
        "fig21",
        "The fixed rivulet at 50 deg, drawn as Fig. 20: the lift falls towards zero as the \
         rivulet moves rearwards.",
    ),
    ("fig22", "The fixed rivulet at 60 deg, drawn as Fig. 20."),
    (
        "fig23",
        "The time-averaged coefficients against the rivulet angle, three series (phi* = 30 and \
         40 degrees from runs, phi* = 35 degrees from the committed default set), with 95 % \
         intervals: the curves the quasi-steady model uses; lift \
         and drag above, the moment (about a tenth of them, and what sets phi0) on its own scale \
         below. The three series are drawn 1 degree apart in phi (phi* = 30 to the left, 40 to \
         the right of the angle computed) so that their error bars stand apart.",
    ),
    (
        "fig24",
        "X - X0, Y - Y0 and phi - phi0 of the three models at 10.5 m/s on one time axis: \
         vortex-driven solid blue, quasi-steady dashed red, linearised dotted green; a circle \
         marks where the normal force on a nonlinear run's rivulet first fell below zero (without \
         adhesion the rivulet would leave the cable there; the run goes on with the rivulet held \
         to the surface) and where a run stopped, if one did. Compare where each rivulet settles \
         against phi0 and how the cable's motion grows or decays after the circle.",
    ),
    (
        "fig24_phase",
        "Y - Y0 against phi - phi0 over the last sixth of the nonlinear runs, one panel per model \
         on its own scale (dot: its start): a closed loop is a limit cycle, a drift a rivulet \
         still moving.",
    ),
    (
        "fig24_spectra",
        "Amplitude spectra of X - X0, Y - Y0 and phi - phi0 over the second half of the runs, \
         with the linear model's modal frequencies at phi0 (the run's start; the findings give \
         the rivulets' mean angles, far from phi0 where the runs left it) and the run's vortex \
         shedding marked: which peaks are the cable's, the rivulet's and the wake's. The axis \
         spans six decades below each panel's largest value, so the quasi-steady spectra \
         (dashed), mostly lower, show as fragments where they rise above it. The largest peak of \
         the vortex-driven phi spectrum need not be any of the marks: the marks are the modes at \
         phi0, and the vortex-driven rivulet settles far from it (the findings give where).",
    ),
    (
        "fig25",
        "The force and torque coefficients of the coupled vortex-driven run, C_x the drag (along \
         the wind) and C_y the lift (across it), each on its own scale: the whole 60 s on the left \
         (the start-up, and isolated peaks a few steps long: a vortex absorbed by the moving \
         wall, or a sheet cut that moves a separation point, docs/figures.md), the last 2 s on the right (the shedding cycles); the findings give the second \
         half's means.",
    ),
    (
        "validation_cp",
        "The plain cylinder's mean pressure on the upper side (from the front, with 95 % intervals) \
         against the measured distributions (Norberg's at Re 3900 as two third parties digitised \
         it, one labelling it Norberg (1994), the other Norberg (1987); they agree within 0.04; \
         Stanton at Re 2.2e4, \
         his values doubled to 1/2 rho U^2: crates/aero-data/data/measured/). Measured flows have \
         their minimum of about -1.1 to -1.2 near 70-80 degrees and a flat base beyond 90; the \
         table of the findings judges each quantity against its band. The model's C_p drops by \
         0.8 from 75 to 80 degrees, far outside its intervals, just behind its mean separation \
         angle, where the nascent vortices are born 0.1 R off the wall (docs/vortex2d.md, 'The \
         nascent shear layer'; that they make the notch is likely, not shown); that point sets the suction peak, the peak's angle and the base plateau's \
         deviation of the table. The findings also give the pressure drag against the library's \
         drag and judge their difference against the consistency target of 0.01.",
    ),
    (
        "plain",
        "The plain cylinder's drag and lift against the dimensionless time t U / D: the vortex \
         method on a body whose coefficients are measured. The grey span is the start-up, left \
         out of the averages; each band is a coefficient's mean with its 95 % interval (the \
         findings give them, the rms lift and St, and the validation figure compares them with \
         measurements).",
    ),
    (
        "conv_time_step_C_d",
        "Mean C_d against the time step, for the plain cylinder and the rivulet at 40 and 60 deg, \
         with 95 % intervals: converged where the last two steps agree within their intervals. \
         The bodies are drawn 0.006 R/U apart about each step computed (the plain cylinder to the \
         left) so that their error bars stand apart.",
    ),
    (
        "conv_time_step_C_l",
        "Mean C_l against the time step, drawn as the C_d study.",
    ),
    (
        "conv_time_step_C_m",
        "Mean C_m of the two rivulet bodies against the time step, drawn as the C_d study (the \
         plain cylinder's is zero by symmetry and is left out, so the axis is the rivulets').",
    ),
    (
        "conv_rules_C_d",
        "The plain cylinder's mean C_d against the time step under the two shedding rules, with \
         95 % intervals: a converged rule settles as the step shrinks. The two rules are drawn \
         0.006 R/U apart about each step computed.",
    ),
    (
        "limit_branch_light_phi",
        "Light damping: the half-range of phi of the quasi-steady runs against U, one colour per \
         category in every diagram (stable cycle, bracketed unstable cycle, equilibrium linearly \
         stable, linearly unstable), solid with circles for R_c = 0 and dashed with triangles for \
         12 mm (where the two radii give the same point, most of them here, the triangle drawn \
         last hides the circle); the grey dotted vertical lines are the linear model's stability \
         boundaries at R_c = 0. Each speed's runs start from phi - phi0 = 0.001, 0.05 and 0.3 rad (the sidecar's \
         initial_phi_deviations_rad): a cycle reached only from larger starts is not drawn.",
    ),
    (
        "limit_branch_light_Y",
        "Light damping: the half-range of Y against U, drawn as the phi diagram (the 12 mm \
         triangles hiding the R_c = 0 circles where the two coincide), without its bracketed \
         unstable cycles (their brackets are starts of phi, with no Y of their own).",
    ),
    (
        "limit_branch_heavy_phi",
        "Heavy damping: the half-range of phi against U, drawn as the light-damping diagram (the \
         two radii's points coincide to the eye: the 12 mm triangles hide the R_c = 0 circles), \
         from the same starts (up to 0.3 rad): a cycle reached only from larger ones is not drawn, and \
         Fig. 24's quasi-steady run at 10.5 m/s, started from 0.5 rad, settles on one of about \
         0.6 rad where this diagram has only the stable equilibrium.",
    ),
    (
        "limit_branch_heavy_Y",
        "Heavy damping: the half-range of Y against U, drawn as the light-damping Y diagram (the \
         two radii's points coincide to the eye: the 12 mm triangles hide the R_c = 0 circles).",
    ),
    (
        "map_rc0mm",
        "Lambda over (U, phi0) at R_c = 0, on a logarithmic colour scale of each sign (its \
         own colour bar; the scale of Fig. 5 is set by Fig. 5's values), with the phi0(U) in use \
         (orange): the verdict at a speed is the colour under the curve. The sharp horizontal \
         change of colour at phi0 = 35 degrees is the coefficients' slope break there (the \
         separation heuristic follows |phi* - phi| with phi* = 35 degrees, and the fit keeps the \
         kink, docs/model.md), not a feature measured in a flow.",
    ),
    (
        "prob_map_rc",
        "The share of coefficient sets for which a point is unstable, with the 50 % line (solid) \
         and the 5 % and 95 % lines (dashed): the band between the dashed lines is the 90 % band \
         of the boundary. Grey where no set has a rivulet equilibrium (nothing there can be \
         unstable, which is not the same as stable). The share is of all sets: where only some \
         have an equilibrium (the lowest speeds; prob_map_rc.csv's P_no_equilibrium), a set \
         without one counts as not unstable, so a low share there can mean that few sets hold a \
         rivulet, not that the rivulet is stable; the one-point pieces of the findings' bands at \
         those speeds come from that.",
    ),
    (
        "prob_map_phi0",
        "The share of coefficient sets unstable over (U, phi0), with the phi0(U) in use. The \
         dashed 95 % contour along the top edge (phi0 = 178-180 degrees) comes from the fits, \
         which hold C_l and C_m at zero on the lee axis, not from anything computed there.",
    ),
    (
        "prob_phi0_band",
        "The 5 %, 50 % and 95 % quantiles of phi0 over the coefficient sets: the spread of the \
         equilibrium that the coefficients' intervals allow. At the lowest speeds only some sets \
         have an equilibrium (prob_equilibrium.csv's P_equilibrium), and the quantiles there are \
         of those sets.",
    ),
    (
        "film_load",
        "The mean surface pressure and wall shear of the vortex run that drive the film. The \
         shear is Thwaites' attached layer's, so it is zero (with no interval) from each \
         separation point round the base, where no attached layer is modelled; the one-point \
         notch of C_p just behind the separation points (at about 75-80 degrees and its mirror) \
         is the model's, as in validation_cp.",
    ),
    (
        "film_profiles",
        "The film's thickness round the cable at four of the wind speeds (film_profiles.csv has all \
         eleven): the upper rivulet is the ridge near the upper separation point, the lower one \
         the ridge near 270 degrees.",
    ),
    (
        "film_upper_mass",
        "The water the film gathers in the upper rivulet against U (no point where it forms \
         none).",
    ),
    (
        "film_upper_angle",
        "The upper rivulet's angle from the film against U, beside the frictionless phi0 of the \
         assumed rivulet mass. The load is this figure's own vortex run (0.5 s start-up, 2 s \
         averaged; film_load), not the embedded plain-cylinder table that assess and the rivulet \
         figure use: the two put the rivulet a few degrees apart.",
    ),
    (
        "film_stability_index",
        "Lambda of the linear model of the paper's light cable (light damping) with the film's \
         rivulet in place of the assumed one, with the stability boundary Lambda = 0 dashed \
         (below it, stable).",
    ),
    (
        "film_rain_map_mass",
        "The water in the upper rivulet over wind speed and rain intensity (grey: no upper \
         rivulet).",
    ),
    (
        "film_rain_map_angle",
        "The upper rivulet's angle over wind speed and rain intensity (grey: no upper rivulet).",
    ),
    (
        "rivulet_move",
        "With the rivulet on the body at phi (the load atlas of the default set), where the steady \
         film puts its upper rivulet, as phi' - phi, one line for each of 8, 10, 12 and 16 m/s (of the nine speeds computed); the dashed black lines \
         are one film cell either side. Within them the body's rivulet is held where it is (every \
         angle of a held range is self-consistent); outside, the film moves it by the amount \
         drawn.",
    ),
    (
        "rivulet_lambda",
        "Lambda of the linear model with the film's rivulet (its angle and water) at the held \
         angles, one line for each of 8, 10, 12 and 16 m/s (of the nine speeds computed): whether a self-consistent rivulet makes the light cable \
         unstable. The left panel's scale is set by the held angle at 35 degrees (Lambda 8-12), \
         the default set's slope break, and a lone angle at 120 degrees; the right panel, 40-100 \
         degrees, leaves both out.",
    ),
    (
        "rivulet_held",
        "The widest held range of body angles against U (its first and last atlas angle; a speed \
         with several ranges has a row each in rivulet_held.csv, and a lone held angle between \
         moved ones, such as 120 degrees at 8-10 m/s, is no range: it is in rivulet_map.csv), beside the one-way film's upper \
         rivulet under the plain section's load (the embedded plain-cylinder table that assess \
         uses, 12 harmonics; the film figure's own shorter vortex run puts it a few degrees \
         apart) and the frictionless phi0 of the scenario's rule.",
    ),
    (
        "film_cable",
        "The paper's light cable at 10 m/s in 10 mm/h of rain (100 m of a cable at 30 degrees), \
         started 10 mm above its equilibrium: above, the amplitude of Y - Y0 (sqrt 2 times its rms over a period) with the rivulet where the rain's film \
         on the moving section puts it (film) and with it held at the steady film's angle (held); \
         below, the film's rivulet angle; on the left under the vortex method's plain-cylinder \
         load, on the right under Norberg's measured C_p (with the vortex method's wall shear). \
         The section takes the quasi-steady loads at the film's rivulet (no vortex flow); the \
         film takes the relative wind's load and the section's acceleration every 5 ms. \
         film_cable_summary.csv has every run's growth rates, the linear model's rate, the \
         rivulet's rocking per millimetre of Y and its phase, also at 12 m/s and on Stavanger \
         C1's mode 3 at 8 m/s normal.",
    ),
    (
        "rivulet_state",
        "Against U: on the left Lambda of the linear model with the film's rivulet at the widest \
         held range's angles from 40 to 100 degrees (its least and greatest; the range's first \
         angle, 35 degrees, where the film's rivulet sits at the coefficient set's slope break, \
         gives 8 to 12 at 8-12 m/s and is in rivulet_held.csv) and with the one-way film's \
         rivulet (under the plain section's load, from 10 m/s), which lies inside the held band; \
         in the middle Lambda of the paper's model at the frictionless phi0 of the scenario's rule \
         with its assumed water (R_c = 0; none at 8 m/s, where there is no equilibrium), with \
         the stability boundary dashed; on the right the film's rivulet water over the whole \
         widest held range (35-100 degrees) and one way. The one-way film at 10 m/s, near its \
         onset, holds less than any held angle: its load is the plain section's, not the body's \
         with the rivulet on it. The paper's assumed water, 0.254 kg/m, is 4 to 12 times the \
         film's.",
    ),
    (
        "strip",
        "Three cables of the example inventory (its assumed rivulet masses, damping and, for Fred \
         Hartman, geometry) in a uniform wind: on the left the whole cable from 40 strips with the \
         sag's slope in each strip's inclination and each strip's rivulet at its own equilibrium \
         (Lambda_n = Re(lambda) / omega_x,n of the largest eigenvalue mode n leads), on the right \
         each mode's section at the cable's inclination (the assess command's model); a colour per \
         mode, the same on both sides; a gap where the section's rivulet has no equilibrium. The \
         y axes run over +-0.005 so that the bands of a few 1e-3 show: the onset spikes, where the \
         rivulet first finds an equilibrium (at the strips' onset only part of the span is wet: \
         strip_lambda.csv's strip_wet_fraction), leave the frame, each point beyond it marked by an \
         open chevron on the edge it left by, some of them by far (strip_lambda.csv has every \
         value). The strips carry one \
         rivulet friction for all modes, the lowest mode's, where each section has its own: the \
         higher modes' second bands (Stavanger's mode 2 near 8 m/s, Fred Hartman's mode 2 near \
         14 m/s) come from that, not from the span. strip_wet_length.csv: for each mode unstable \
         with the whole span wet, the shortest wet stretch that keeps it unstable at its worst \
         such speed, from either anchorage or centred (the rest dry).",
    ),
];

/// The caption of the plot written as `stem`, if it has one.
pub fn caption(stem: &str) -> Option<&'static str> {
    CAPTIONS.iter().find(|(s, _)| *s == stem).map(|(_, c)| *c)
}

#[cfg(test)]
mod tests {
    use super::{CAPTIONS, caption};
    use crate::reproduce::figures::FIGURES;

    #[test]
    fn every_plot_has_a_caption_and_every_caption_a_plot() {
        let stems: Vec<&str> = FIGURES
            .iter()
            .flat_map(|f| f.plots.iter().map(|p| p.stem()))
            .collect();
        for stem in &stems {
            assert!(caption(stem).is_some(), "no caption for {stem}");
        }
        for (stem, _) in CAPTIONS {
            assert!(
                stems.contains(stem),
                "a caption for {stem}, which no figure draws"
            );
        }
    }
}
