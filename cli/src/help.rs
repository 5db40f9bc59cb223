//! The help texts. Sections shared by several texts are macros so that `concat!` can join
//! them at compile time.

/// Printed after a usage error, on stderr.
pub const USAGE_HINT: &str = "usage: fluxgate simulate --layout FILE < angles.csv > readings.csv
       fluxgate solve --layout FILE --method exact|paper|nominal|orthogonal < readings.csv
       fluxgate sweep --layout FILE [--built FILE] --method M --alpha R --theta R --phi R --dip R
       fluxgate budget --layout FILE --tolerance FILE --method M [--samples N] [--seed S] ...
       fluxgate housing --length L --diameter d --beta R
       fluxgate field < places.csv > field.csv
       fluxgate calibrate --layout NOMINAL [--fit KEYS] [--report FILE] < stations.csv > fitted.json
       fluxgate stations --count N [--plan optimal|classic12|classic24] [--tolerance FILE]
       fluxgate qc --layout FILE (--place LAT,LON,ALT_KM,DATE | --field-total NT --dip DEG) < survey.csv
       fluxgate emit --layout FILE --format motioncal|uni|csv --count N [--rate HZ]
       fluxgate report --candidate NAME=LAYOUT_FILE ... --tolerance FILE --core L,D
       fluxgate --help   (formats, conventions, exit codes, examples)
       fluxgate COMMAND --help";

macro_rules! layout_section {
    () => {
        r#"LAYOUT FILE (--layout FILE)
    A JSON object saying where the three fluxgates' sensitivity axes point in the housing.
    Every value is a number of DEGREES; a missing key is 0, so {} is the classic orthogonal
    sensor. The keys (the paper's symbols):
        beta1    β1   F_x's intended tilt from x_b towards -z_b, in the x_b z_b plane
        beta2    β2   F_y's intended tilt from y_b towards +z_b, in the y_b z_b plane
        dbeta1   Δβ1  error of β1 as built
        dbeta2   Δβ2  error of β2 as built
        delta_x  δx   F_x turned out of the x_b z_b plane, about z_b
        delta_y  δy   F_y turned out of the y_b z_b plane, about z_b
        lambda   λ    F_z tilted off z_b by a turn about x_b (in the y_b z_b plane)
        epsilon  ε    F_z tilted off z_b by a turn about y_b (in the x_b z_b plane)
    Optionally, each channel's bias and scale (a real instrument's; missing: ideal), so that
    F = diag(s) K m + b and g_read = diag(s_g) g + b_g (simulate adds them, solve undoes them):
        bias_x, bias_y, bias_z        fluxgate biases, fractions of |M| (default 0)
        scale_x, scale_y, scale_z     fluxgate scale factors (default 1)
        gbias_x, gbias_y, gbias_z     accelerometer biases, fractions of |G| (default 0)
        gscale_x, gscale_y, gscale_z  accelerometer scale factors (default 1)
    Example: {"beta1": 40, "beta2": -35, "dbeta1": 0.5, "delta_y": -0.2, "lambda": 0.1}
    Each key at most once; a UTF-8 byte-order mark before the object is skipped. A bias must
    be within -0.5 to 0.5 (of |M| or |G|) and a scale within 0.5 to 2: what a sensor can
    have (a real one's are within 1e-2 of ideal).
    Errors (exit status 2, message on stderr): the file cannot be read, is larger than 1 MB,
    is not UTF-8, not valid JSON or not an object; an unknown key or a key given twice
    (named); a value that is not a number (its key named); a bias or scale outside its range
    (named); a degenerate layout, i.e. two sensitivity axes parallel or all three in one plane
    (e.g. beta1 = 90 puts F_x along F_z): the model's message says which axes.
"#
    };
}

macro_rules! conventions_section {
    () => {
        r#"CONVENTIONS
    R0, the reference frame: x0 horizontal to magnetic north, y0 horizontal east, z0 down
    (north/east/down). Gravity G = (0, 0, 1), the geomagnetic field M = (cos ν, 0, sin ν).
    Rb, the body frame: z_b along the tool's axis, x_b and y_b across it. The accelerometers
    gx, gy, gz read G's components along x_b, y_b, z_b (gz = +1 for a tool hanging straight
    down); Fx, Fy, Fz each read M's projection on that fluxgate's sensitivity axis (set by the
    layout). R0 -> Rb is three turns: α about z0, then θ about the new y, then φ about the new
    z (= z_b); so g = (-cos φ sin θ, sin φ sin θ, cos θ). All angles are in degrees:
        alpha         α  magnetic azimuth of the tool axis, from magnetic north towards east;
                         output in [0, 360)
        theta         θ  zenith angle (inclination): 0 = vertical pointing down,
                         90 = horizontal; output in [0, 180]
        phi           φ  visir angle (gravity toolface): roll about the tool's own axis;
                         output in [0, 360)
        dip           ν  magnetic dip: 0 at the magnetic equator, +90 at the north magnetic
                         pole (tan ν = vertical / horizontal field); output in [-90, 90]
        toolface_mag     magnetic toolface α + φ; output in [0, 360)
"#
    };
}

macro_rules! csv_section {
    () => {
        r#"CSV
    Comma-separated UTF-8 text on stdin and stdout, the first line a header. Input columns are
    found by name (exact, case-sensitive; blanks around names and values are ignored), in any
    order; other columns are ignored. Input numbers are decimal or scientific (12.5, -3e-4).
    Output numbers have full precision, in the shortest form that reads back as the same
    64-bit float (0.1, 359.99999999999994, 1e-7); negative zero is printed as 0.0. The data is
    streamed row by row, so a file of any length needs little memory. Lines end with LF or
    CRLF; blank lines are skipped; a UTF-8 byte-order mark is skipped. Every row is one line:
    a field may be quoted ("1.5", "a, note"), but a quoted field that runs over a line break
    (a quote left open) makes a bad row, named by its first line. A line (with any blank lines
    before it) is at most 64 kB: a longer one stops the stream there, named (exit status 1;
    2 if it is the header). Line numbers in messages are lines of the file, the header being
    line 1.
"#
    };
}

macro_rules! exit_section {
    () => {
        r#"EXIT STATUS
    0  every row was simulated or solved
    1  some row has an error (its output row is still written; see above), or reading stdin
       or writing stdout failed, or a line was longer than 64 kB (the rows before it are
       written); stderr says how many rows and the first one's line, or where it stopped
    2  usage error, with a message on stderr and nothing on stdout: bad, missing or repeated
       flags, unknown command or method, unreadable or invalid layout file, a method that
       cannot be used with the layout, an input header without the required columns (or
       with one of them twice, or longer than 64 kB)
"#
    };
}

macro_rules! examples_section {
    () => {
        r#"EXAMPLES
    echo '{"beta1": 40, "beta2": -35, "dbeta1": 0.5, "lambda": 0.1}' > layout.json
    printf 'alpha,theta,phi,dip\n123,37,250,70\n' > angles.csv
    fluxgate simulate --layout layout.json < angles.csv > readings.csv
    fluxgate solve --layout layout.json --method exact < readings.csv    # gives back 123,37,250,70
    # how far off are the paper's eq. (10) and the orthogonal formulas for this layout?
    fluxgate solve --layout layout.json --method paper < readings.csv
    fluxgate solve --layout layout.json --method orthogonal < readings.csv
"#
    };
}

macro_rules! simulate_section {
    () => {
        r#"fluxgate simulate: the six readings a tool would give in a given orientation.

USAGE
    fluxgate simulate --layout FILE [--profile P --field-total NT [--gravity M_S2]]
                      [--noise-g S] [--noise-m S] [--seed N] < angles.csv > readings.csv

OPTIONS
    --layout FILE   the fluxgates' layout, a JSON object in degrees (required; see LAYOUT FILE)
    --profile P     write the readings as a tool does: its columns, signs and units
                    (`normalised`, `si` or a profile file; see `fluxgate qc --help`), the
                    input's other columns (depth, station) copied ahead
    --place LAT,LON,ALT_KM,DATE | --field-total NT [--gravity M_S2]
                    the magnitudes of readings in units (required for them, refused
                    without them; each row's dip is its own)
    --noise-g S, --noise-m S
                    reading noise, 1 sigma per accelerometer / fluxgate channel as a
                    fraction of |G| / |M| (0 to 0.1), drawn per row from --seed (default 1)
                    and the row's line: the same bytes whatever the cores or the profile
    -h, --help      print this help

INPUT (stdin)
    A header with the columns alpha,theta,phi,dip: orientation and magnetic dip in degrees
    (see CONVENTIONS).
OUTPUT (stdout)
    The header gx,gy,gz,Fx,Fy,Fz, then one row per input row, in order, for unit fields
    (|G| = |M| = 1): gx, gy, gz gravity in Rb; Fx, Fy, Fz the three fluxgates' readings.
BAD ROWS
    A row with a value missing, empty, not a number or out of its range — theta outside 0 to
    180, dip outside -90 to 90, alpha or phi beyond ±1e6 (angles wrap, but a float that
    large has no digits of a turn left), anything not finite — or running over a line break
    in a quoted field is written as an empty row (",,,,,") so that output rows stay aligned
    with input rows. stderr names its line and column (`fluxgate simulate: line 7, column
    theta: 200 is outside 0 to 180 degrees (θ, the zenith angle)`; the first 20 such rows one
    by one), and the exit status is 1.
"#
    };
}

macro_rules! solve_section {
    () => {
        r#"fluxgate solve: azimuth, inclination, toolface and dip from the six readings.

USAGE
    fluxgate solve --layout FILE --method METHOD [--profile P] < readings.csv > angles.csv

OPTIONS
    --layout FILE     the fluxgates' layout, a JSON object in degrees (required; see LAYOUT
                      FILE)
    --method METHOD   how to recover the field in Rb from Fx, Fy, Fz (required):
        exact         m = K⁻¹F: exact, using every angle of the layout
        paper         the paper's "refined" eq. (10) as printed, using every angle; an
                      approximation whose error grows with the tilts β1, β2
        nominal       eq. (7): knows beta1 and beta2 only, not the deviations
        orthogonal    eq. (5) on the raw readings, as if the fluxgates were orthogonal
    --declination D   the local declination, degrees east (-180 to 180; `fluxgate field`
                      gives it): adds a last column alpha_true = alpha + D, in [0, 360)
    --format F        read a live board's lines instead of a CSV file: motioncal, uni or
                      csv (see `fluxgate emit --help`); each row is written and flushed as
                      its line completes, lines that are not the format's are counted on
                      stderr (never fatal); the output has one row per reading
    --profile P       a tool's own columns, axis order, signs and units (`normalised`, `si`
                      or a profile file; see `fluxgate qc --help`). The columns the profile
                      does not use (depth, time, station) are copied ahead of the angles;
                      with `normalised` and no other columns the output is the same bytes
    --place LAT,LON,ALT_KM,DATE | --field-total NT [--gravity M_S2]
                      the reference magnitudes readings in units are divided by; needed only
                      when the layout has channel biases (fractions of |G| and |M|)
    -h, --help        print this help

INPUT (stdin)
    A header with the columns gx,gy,gz,Fx,Fy,Fz, in any consistent units: only directions
    count, so g and F may each be scaled freely.
OUTPUT (stdout)
    The header alpha,theta,phi,dip,toolface_mag,error, then exactly one row per input row, in
    order: degrees (see CONVENTIONS), alpha, phi and toolface_mag in [0, 360), theta in
    [0, 180], dip in [-90, 90]; `error` is empty for a solved row.
ROWS THAT CANNOT BE SOLVED
    keep their place: the angles the row does not determine are left empty and `error` says
    why (CSV-quoted when it holds a comma or a quote):
    - a value missing, empty, not a number or not a finite one (NaN, inf): every angle
      empty; `error` names the line and the column, e.g. `line 7, column gz: "abc" is not a
      number`
    - a quoted field running over a line break: every angle empty, `error` names the line
    - no gravity (all g zero), a zero field: every angle empty
    - the tool vertical, pointing down (sin θ < 1e-6): alpha and phi are not separately
      defined and are empty; theta, dip and toolface_mag (α + φ) are given
    - the tool pointing straight up: only theta and dip are given
    - no horizontal field (|cos ν| < 1e-6, as at a magnetic pole): alpha and toolface_mag
      are empty
    Any such row makes the exit status 1; stderr gives the count and the first one's line.
"#
    };
}

macro_rules! review_conventions_section {
    () => {
        r#"ERRORS AND RANGES
    Every error is recovered − true, in degrees, wrapped into (-180, 180], for alpha, theta,
    phi, dip and the magnetic toolface alpha + phi. Where the readings do not determine an
    angle (vertical, pointing up, no horizontal field) its cell is empty and `error` says why.
    R, a value or a range of degrees: `45`, or `start:stop:step` meaning start, start+step,
    ... up to and including stop where the grid lands on it (within 1e-9 of a step). A step
    <= 0, a stop before the start, a non-number, or more than 10 000 000 points in all is a
    usage error (exit status 2); so is, for sweep, a theta outside 0 to 180, a dip outside
    -90 to 90, or an alpha or phi beyond ±1e6 (named).
"#
    };
}

macro_rules! sweep_section {
    () => {
        r#"fluxgate sweep: the instrument's errors over a grid of orientations and dips.

USAGE
    fluxgate sweep --layout FILE [--built FILE] --method METHOD
                   --alpha R --theta R --phi R --dip R > errors.csv

    The readings come from the sensor AS BUILT (--built; default: the --layout file), the
    method recovers with the layout it BELIEVES (--layout): `orthogonal` ignores it,
    `nominal` uses its beta1 and beta2, `paper` and `exact` all of it. With both the same,
    `exact` has no error; otherwise the errors are what the mismatch costs.

OPTIONS
    --layout FILE    the layout the instrument's algorithm uses (required)
    --built FILE     the layout the readings come from (default: the --layout file)
    --method METHOD  exact, paper, nominal or orthogonal (required; see `fluxgate solve`)
    --alpha R  --theta R  --phi R  --dip R
                     the grid, degrees (all four required): a value or start:stop:step
OUTPUT (stdout)
    alpha,theta,phi,dip,err_alpha,err_theta,err_phi,err_dip,err_toolface_mag,error
    one row per grid point, nested: alpha outermost, then theta, phi, dip innermost.
EXIT STATUS
    0 every point solved; 1 some point does not determine every angle (its row is written,
    stderr counts them), or writing failed; 2 usage error, nothing on stdout.
EXAMPLE
    echo '{"beta1": 45, "beta2": 45}' > drawing.json
    echo '{"beta1": 45, "beta2": 45, "dbeta1": 0.2, "delta_x": 0.1}' > built.json
    fluxgate sweep --layout drawing.json --built built.json --method exact \
        --alpha 0:90:90 --theta 30 --phi 0 --dip 70 | cut -d, -f1,5,8,9
    alpha,err_alpha,err_dip,err_toolface_mag
    0.0,0.0,0.15927529788487504,0.0
    90.0,0.259242610561472,0.01730558066604715,0.259242610561472
    (pointing north, F_x's tilt error moves only the dip; east, it turns the azimuth by
    0.26°; err_theta and err_phi are rounding only: the accelerometers are exact here)
"#
    };
}

macro_rules! budget_section {
    () => {
        r#"fluxgate budget: what error a tolerance leaves, over random builds, noise and orientations.

USAGE
    fluxgate budget --layout FILE --tolerance FILE --method METHOD [--samples N] [--seed S]
                    [--theta A:B] [--dip D] [--output summary|samples|contributions]

    Each trial draws an as-built layout (the --layout file plus independent normal
    deviations with each key's 1σ), a random orientation (alpha and phi uniform in [0, 360),
    theta with cos(theta) uniform over A:B), simulates the readings at dip D, adds
    independent normal noise to each reading channel, and solves with the method, which
    believes the --layout file. Same inputs and seed: the same bytes, on every machine.

OPTIONS
    --layout FILE     the believed layout (required)
    --tolerance FILE  JSON, 1σ per term (required): the eight layout keys in degrees,
                      noise_g and noise_m as fractions of |G| and |M| per channel, and the
                      twelve channel terms of the layout file (bias_x ... gbias_z as fractions
                      of |M| or |G|, scale_x ... gscale_z as pure numbers); a missing key is
                      0; an unknown key, a key given twice, a non-number, a negative or
                      non-finite value, one above the largest 1σ taken (10 degrees for a
                      layout key, 0.1 for the rest), a file over 1 MB is a usage error.
                      e.g. {"dbeta1": 0.2, "delta_x": 0.1, "noise_m": 1e-3, "bias_x": 2e-3}
    --method METHOD   exact, paper, nominal or orthogonal (required)
    --samples N       trials, 1 to 10 000 000 (default 100000)
    --seed S          seed of the random stream, 0 to 2^64-1 (default 1)
    --theta A:B       inclination range, 0 <= A <= B <= 180 degrees (default 5:175)
    --dip D           magnetic dip, within ±90 degrees (default 70)
    --output summary  (default) one row per quantity (alpha, theta, phi, dip, toolface_mag):
                      quantity,samples,mean,std,rms,p50_abs,p95_abs,p99_abs,max_abs,linear_rms
                      samples counts the trials that determined that quantity (stderr says
                      how many did not); std is the population deviation (rms² = mean² +
                      std²); pNN_abs are percentiles of |error|, linearly interpolated;
                      linear_rms is the first-order prediction: at each sampled orientation
                      e0² + Σ (∂e/∂t · σ_t)² over the 26 terms (8 layout keys, 6 noise
                      channels, 12 channel biases and scales),
                      e0 the error with no deviation and no noise (0 unless the method is
                      approximate for the layout), averaged over the orientations, rooted.
    --output samples  one row per trial, columns as `fluxgate sweep`, for histograms
    --output contributions
                      each non-zero term of the tolerance file alone (noise_g and noise_m
                      each stand for their three channels), same seed, sorted by rms_alpha:
                      term,rms_alpha,p95_abs_alpha,rms_theta,p95_abs_theta,linear_rms_alpha,
                      linear_rms_theta
EXIT STATUS
    0 done; 1 writing failed; 2 usage error (bad option, layout or tolerance file, a method
    that cannot use the layout), nothing on stdout.
EXAMPLE
    echo '{"beta1": 45, "beta2": 45}' > drawing.json
    echo '{"dbeta1": 0.2, "dbeta2": 0.2, "delta_x": 0.1, "delta_y": 0.1}' > fixture.json
    fluxgate budget --layout drawing.json --tolerance fixture.json --method exact \
        | cut -d, -f1,2,5,7,10
    quantity,samples,rms,p95_abs,linear_rms
    alpha,100000,0.39877106782852656,0.8495002029489748,0.39867089908593256
    theta,100000,4.86287864258421e-15,1.4210854715202004e-14,4.86287864258421e-15
    phi,100000,1.2250941850757885e-14,2.842170943040401e-14,1.2250941850757885e-14
    dip,100000,0.136246386041956,0.28948036674805466,0.13612609829365674
    toolface_mag,100000,0.398771067828527,0.8495002029489733,0.39867089908593256
    A fixture that knows beta to 0.2° and delta to 0.1° leaves 0.40° rms of azimuth error
    (0.85° at p95) on this 45° layout; the first-order figure (0.399°) agrees. theta and
    phi: rounding only. `--output contributions` says which term dominates.
"#
    };
}

macro_rules! housing_section {
    () => {
        r"fluxgate housing: the bore a tilted fluxgate core needs, and what the tilt costs.

USAGE
    fluxgate housing --length L --diameter d --beta R > housing.csv
    fluxgate housing --length L --diameter d --beta R --layout FILE --tolerance FILE
                     --method METHOD [--samples N --seed S --theta A:B --dip D]

    A core is a cylinder of length L and diameter d (mm), centred on the housing axis, its
    axis tilted by beta out of the cross-section plane.
        inner_diameter = sqrt(L² + d²)             when L·tan|beta| <= d
                       = L·cos|beta| + d·sin|beta|  otherwise
        axial_extent   = L·sin|beta| + d·cos|beta|
        noise_gain     = sqrt(1 + sin²beta) / cos beta   (eq. 7: equal independent noise on
                         F_x and F_z, amplified into m_x)
OPTIONS
    --length L     core length, mm (> 0)
    --diameter d   core diameter, mm (> 0, at most L)
    --beta R       tilt, degrees: a value or start:stop:step, every |beta| < 90
  With --tolerance, the column p95_abs_alpha: the p95 |azimuth error| of the budget
  (as `fluxgate budget` runs it) at each tilt, the believed layout's beta1 = beta2 = beta:
    --layout FILE      the believed layout (its other deviations are kept)
    --tolerance FILE   1 sigma per term (JSON, as `fluxgate budget` reads it)
    --method METHOD    exact, paper, nominal or orthogonal
    --samples N        trials per tilt (default 4000)
    --seed S, --theta A:B, --dip D   as for `fluxgate budget` (1, 5:175, 70)
OUTPUT (stdout)
    beta,inner_diameter,axial_extent,noise_gain[,p95_abs_alpha]  (empty where undefined)
EXIT STATUS
    0 done; 1 writing failed; 2 usage error, nothing on stdout.
EXAMPLE
    fluxgate housing --length 30 --diameter 3 --beta 0:60:30
    beta,inner_diameter,axial_extent,noise_gain
    0.0,30.14962686336267,3.0,1.0
    30.0,27.48076211353316,17.598076211353316,1.2909944487358056
    60.0,17.59807621135332,27.480762113533157,2.6457513110645903
"
    };
}

/// `fluxgate sweep --help`.
pub const SWEEP: &str = concat!(
    sweep_section!(),
    "\n",
    review_conventions_section!(),
    "\n",
    layout_section!(),
    "\n",
    conventions_section!()
);

/// `fluxgate budget --help`.
pub const BUDGET: &str = concat!(
    budget_section!(),
    "\n",
    review_conventions_section!(),
    "\n",
    layout_section!(),
    "\n",
    conventions_section!()
);

/// `fluxgate housing --help`.
pub const HOUSING: &str = housing_section!();

/// `fluxgate simulate --help`.
pub const SIMULATE: &str = concat!(
    simulate_section!(),
    "\n",
    layout_section!(),
    "\n",
    conventions_section!(),
    "\n",
    csv_section!(),
    "\n",
    exit_section!(),
    "\n",
    examples_section!()
);

/// `fluxgate solve --help`.
pub const SOLVE: &str = concat!(
    solve_section!(),
    "\n",
    layout_section!(),
    "\n",
    conventions_section!(),
    "\n",
    csv_section!(),
    "\n",
    exit_section!(),
    "\n",
    examples_section!()
);

/// `fluxgate --help` and `fluxgate help`: the overview, then both commands in full.
pub const TOP: &str = concat!(
    r"fluxgate: the model of a three-component fluxgate azimuth sensor with tilted fluxgates
(Milovzorov & Yasoveev, Avtometriya 2018) on the command line. Simulate what the instrument
reads in a given orientation, or solve the orientation from what it reads. CSV in on stdin,
CSV out on stdout, one output row per input row.

USAGE
    fluxgate simulate --layout FILE < angles.csv > readings.csv
    fluxgate solve --layout FILE --method METHOD < readings.csv > angles.csv
    fluxgate sweep --layout FILE [--built FILE] --method M --alpha R --theta R --phi R --dip R
    fluxgate budget --layout FILE --tolerance FILE --method M [--samples N] [--seed S] ...
    fluxgate housing --length L --diameter d --beta R
    fluxgate field < places.csv > field.csv
    fluxgate calibrate --layout NOMINAL [--fit KEYS] [--report FILE] < stations.csv > fitted.json
    fluxgate stations --count N [--plan optimal|classic12|classic24] [--tolerance FILE]
    fluxgate qc --layout FILE [--profile P] (--place LAT,LON,ALT_KM,DATE | --field-total NT
                --dip DEG [--gravity M_S2]) [--limits FILE | --limits-from TOLERANCE]
                < survey.csv > qc.csv
    fluxgate emit --layout FILE --format motioncal|uni|csv --count N [--rate HZ] [--motion M]
    fluxgate report --candidate NAME=LAYOUT_FILE ... --tolerance FILE --core L,D [--output FILE]
    fluxgate help [COMMAND]  |  fluxgate [COMMAND] --help  |  fluxgate --version

COMMANDS
    simulate   alpha,theta,phi,dip (degrees)  ->  gx,gy,gz,Fx,Fy,Fz
    solve      gx,gy,gz,Fx,Fy,Fz  ->  alpha,theta,phi,dip,toolface_mag,error (degrees)
  design review (no input on stdin; see each command's --help):
    sweep      errors over a grid of orientations, as built vs as believed
    budget     a tolerance budget: Monte Carlo beside the linearised figure
    housing    the bore a tilted core needs, against the tilt
    field      lat,lon,alt_km,date  ->  the dip and declination there (WMM2025)
    calibrate  a test stand's stations  ->  the fitted layout file, and a report
    stations   a test stand's plan (alpha,theta,phi,dip), and the 1 sigma it would give
  survey quality control (a survey file on stdin):
    qc         each station's total gravity, total field and dip against the Earth's there
  a live sensor:
    emit       a simulated board's lines (motioncal, uni, csv), for `solve --format`
  the review's deliverable:
    report     candidates side by side, requirements judged: one HTML file, or JSON

",
    layout_section!(),
    "\n",
    conventions_section!(),
    "\n",
    csv_section!(),
    "\n",
    exit_section!(),
    "\n",
    examples_section!(),
    "\n----------------------------------------------------------------------------------\n",
    simulate_section!(),
    "\n----------------------------------------------------------------------------------\n",
    solve_section!(),
    "\n----------------------------------------------------------------------------------\n",
    sweep_section!(),
    "\n",
    review_conventions_section!(),
    "\n----------------------------------------------------------------------------------\n",
    budget_section!(),
    "\n----------------------------------------------------------------------------------\n",
    housing_section!()
);

/// `fluxgate field --help`.
pub const FIELD: &str = r"fluxgate field: the geomagnetic field at places on Earth, from the World Magnetic Model 2025
(NOAA/BGS): the dip ν the sensor model needs, and the declination D that makes a magnetic
azimuth true (α_true = α + D).

USAGE
    fluxgate field < places.csv > field.csv

INPUT
    A header with the columns lat,lon,alt_km,date (any order, other columns ignored):
    geodetic latitude and longitude in degrees on WGS 84 (north and east positive; longitude
    -180 to 360), altitude in km above the WGS 84 ellipsoid (-1 to 850), and the day as an ISO
    date YYYY-MM-DD. WMM's decimal year is year + (day of year - 1) / days in that year. Only
    WMM2025's span is taken: 2025-01-01 to 2029-12-31.

OUTPUT
    lat,lon,alt_km,date,declination,dip,total_nT,horizontal_nT,vertical_nT,zone,error, one row
    per input row, in order: D (degrees, positive east), the dip (WMM's inclination I, degrees,
    positive down), F, H and Z (nT), WMM's zone (`ok`; `caution` where H < 6000 nT; `blackout`
    where H < 2000 nT, around a magnetic pole, where the declination is not reliable). A row
    that cannot be read, or a place or date outside the model, keeps its place with its number
    cells empty (lat, lon and alt_km too; the date is kept if it is one) and `error` saying
    why. Rows are lines as for `fluxgate simulate` (see its CSV section: a quoted line break
    makes a bad row, a line is at most 64 kB).

EXIT STATUS
    0 every row has its field; 1 some rows have an error (named on stderr, first line first),
    or a line longer than 64 kB stopped the stream (the rows before it written); 2 a usage
    error (a missing column, a header over 64 kB, an option), nothing written.

EXAMPLE
    $ printf 'lat,lon,alt_km,date\n70.26,-148.6,0,2026-01-01\n61.0,73.4,0,2026-06-01\n' | fluxgate field
    lat,lon,alt_km,date,declination,dip,total_nT,horizontal_nT,vertical_nT,zone,error
    70.26,-148.6,0.0,2026-01-01,14.243644,80.61691,57094.28,9308.349,56330.375,ok,
    61.0,73.4,0.0,2026-06-01,16.777948,78.122795,59685.71,12284.206,58407.89,ok,";

/// `fluxgate calibrate --help`.
pub const CALIBRATE: &str = r"fluxgate calibrate: the build deviations and channel biases and scales behind a test
stand's readings, fitted by nonlinear least squares (Levenberg-Marquardt) from the nominal
layout, with each estimate's 1 sigma.

USAGE
    fluxgate calibrate --layout NOMINAL [--fit KEYS] [--report FILE]
                       [--report-format text|json] < stations.csv > fitted.json
    fluxgate calibrate --layout NOMINAL --mode field --dip D [--fit KEYS[,dip]] ... < readings.csv

INPUT (stdin, CSV with a header). Stand mode (the default): one row per station, its known
orientation and dip and the six readings: alpha,theta,phi,dip,gx,gy,gz,Fx,Fy,Fz (degrees;
readings in the model's unit fields, as `fluxgate simulate` writes them). Field mode: the six
readings only (gx,gy,gz,Fx,Fy,Fz): each station's azimuth is fitted too, θ and φ come from its
accelerometers, and the field's unit strength and the dip tie the stations together. Other
columns are ignored.

OPTIONS
    --layout NOMINAL       the layout file to start from; every term not fitted keeps its value
    --fit KEYS             comma-separated terms to fit (default: dbeta1,dbeta2,delta_x,delta_y,
                           lambda,epsilon,bias_x,bias_y,bias_z,scale_x,scale_y,scale_z; any of
                           gbias_x … gscale_z too; beta1 and beta2 only enter with dbeta1, dbeta2)
    --mode stand|field     known orientations (default), or unknown ones (multi-station
                           analysis): every term is determined when the stations' gravity
                           directions differ; with all stations vertical a common turn of the
                           fluxgates about z_b is a change of azimuth, and the fit says so
    --dip D                field mode: the local dip, degrees (held; with `dip` in --fit, the
                           start of its fit); WMM2025's at --place when not given
    --profile P            the stations in a tool's own columns and units (`normalised`, `si`
                           or a profile file; see `fluxgate qc --help`), divided by the
                           reference magnitudes before the fit: the fitted layout stays in
                           the model's units, and the report gives each bias in the
                           profile's unit too (JSON: parameters.KEY.in_unit)
    --place LAT,LON,ALT_KM,DATE | --field-total NT [--gravity M_S2]
                           the reference magnitudes (required for readings in units)
    --report FILE          write the report there instead of stderr
    --report-format F      text (default) or json: {mode, stations, iterations, converged,
                           residual_rms, parameters: {KEY: {nominal, estimate, sigma}},
                           noise: [{sensor, sigma, dof}], correlations: [{a, b, r}],
                           outliers: [station numbers, from 1]}, and dip: {start, estimate,
                           sigma} when it is fitted

OUTPUT: the fitted layout file on stdout (every key, a term not fitted exactly as given), which
`solve` accepts. The report: each term's nominal value, estimate, 1 sigma and change; each
sensor's noise as estimated from its own residuals (fluxgates, and accelerometers when their
terms are fitted), with its own degrees of freedom (its readings less the unknowns they
determine); the residual rms per channel; stations with a reading more than 3 sigma (its own
sensor's) off the fit; the largest correlations, |r| > 0.9 flagged as not separable.
Each 1 sigma is (J'WJ)^-1 at the solution, each sensor's readings weighted by 1/noise^2: a
stand's accelerometers and fluxgates have different noise, and one pooled residual would be
wrong for both. In the field mode the accelerometers' noise also reaches the fluxgate
residuals through theta and phi; the 1 sigma treats it as fluxgate noise (measured: within
20% of the spread of repeated fits at MWD-grade noise).

EXIT STATUS: 0 fitted; 1 the report or the fitted layout could not be written (e.g. --report
in a directory that does not exist), or stdin could not be read; 2 a usage error, nothing on
stdout: too few stations for the terms, or a sensor whose readings leave no degree of freedom
for its noise (sigma cannot be estimated), a term no station excites or two it cannot tell
apart (named), a fit whose numbers overflow (readings far outside the unit fields), a value
that is not a finite number (NaN, inf: its line and column named), stdin that is not CSV
(a row with more or fewer fields than the header), not UTF-8 text (its line named) or larger
than 32 MB, a station with a dip outside -90..90, an unusable layout.
";

/// `fluxgate stations --help`.
pub const STATIONS: &str = r"fluxgate stations: plan a test stand before a single reading is taken — the classic
sequences or a D-optimal plan — and, with a reading noise, the 1 sigma each term of a stand
fit (dbeta1 … scale_z, as `fluxgate calibrate` fits by default) would have.

USAGE
    fluxgate stations --count N [--plan optimal] [--layout NOMINAL] [--tolerance FILE] [--dip D]
    fluxgate stations --plan classic12|classic24 [--layout NOMINAL] [--tolerance FILE] [--dip D]

OPTIONS
    --plan P          optimal (default): N stations chosen one by one from a grid (theta every
                      30 degrees, toolface every 45, heading every 90), each the one that most
                      increases det(J^T W J); classic12: the tool down, level and up at four
                      toolfaces; classic24: theta 30, 90, 150 at eight toolfaces
    --count N         stations in the optimal plan (1 to 1000; the twelve default terms need
                      at least 4, and a plan too small to tell two terms apart says which)
    --layout NOMINAL  the nominal layout (default: orthogonal, {})
    --tolerance FILE  its noise_g and noise_m are the reading noise (1 sigma per reading, both
                      above zero): the predicted 1 sigma per term goes to stderr
    --dip D           the stand's local dip, degrees (default 70)
    --profile P --place LAT,LON,ALT_KM,DATE | --field-total NT [--gravity M_S2]
                      give each bias's predicted 1 sigma in the profile's unit too (nT, mg:
                      sigma times the reference magnitude)

OUTPUT: alpha,theta,phi,dip per station on stdout, ready for `fluxgate simulate` (and, with
the readings pasted beside it, for `fluxgate calibrate`).

EXIT STATUS: 0; 2 a usage error (a zero noise, a plan that cannot determine the terms, a bad
option).
";

/// `fluxgate qc --help`.
pub const QC: &str = r#"fluxgate qc: the survey's gross-error check. Each station's measured total gravity, total
field and dip against what the Earth has at the place (WMM2025 and WGS 84 normal gravity), or
the numbers given, within limits (ISCWSA eBook section 22.1; the common defaults 2.5 mg,
300 nT, 0.45 degrees).

USAGE
    fluxgate qc --layout FILE [--method exact] [--profile P]
                (--place LAT,LON,ALT_KM,DATE | --field-total NT --dip DEG [--gravity M_S2])
                [--limits FILE | --limits-from TOLERANCE_FILE] < survey.csv > qc.csv

OPTIONS
    --layout FILE       the layout the instrument believes (see fluxgate --help)
    --method M          exact (default), paper, nominal or orthogonal
    --profile P         how the file's columns become the readings: `normalised` (default:
                        columns gx,gy,gz,Fx,Fy,Fz as fractions of the reference magnitudes),
                        `si` (the same columns in m/s2 and nT), or a profile file:
                          {"gravity": {"columns": ["GX","GY","GZ"], "signs": [1,-1,1],
                                       "unit": "mg", "scale": 1},
                           "field":   {"columns": ["HX","HY","HZ"], "signs": [1,-1,1],
                                       "unit": "nT", "scale": 1}}
                        columns: the header's names for g_x, g_y, g_z (along x_b, y_b, z_b)
                        and F_x, F_y, F_z (the fluxgates in the model's order); signs +1 or
                        -1 (default all +1); a value in the unit is sign x scale x raw
                        (scale for counts, default 1); gravity units m/s2, g (9.80665 m/s2),
                        mg, reference; field units nT, uT, mG (100 nT), G, reference
    --place LAT,LON,ALT_KM,DATE
                        the reference from WMM2025 (total field, dip) and normal gravity
                        (Somigliana, with the second-order height term of NIMA TR8350.2
                        eq. 4-3) at geodetic LAT, LON (degrees), ALT_KM above the ellipsoid,
                        on DATE (YYYY-MM-DD, 2025-01-01 to 2029-12-31)
    --field-total NT --dip DEG [--gravity M_S2]
                        the reference given (gravity 9.80665 m/s2 unless given)
    --limits FILE       {"gtotal_mg": 2.5, "btotal_nT": 300, "dip_deg": 0.45} (a missing key
                        keeps its default)
    --limits-from TOLERANCE_FILE
                        each station's own limits: three times the linearised 1 sigma of the
                        total gravity, total field and dip at its orientation and the
                        reference field, for the build the tolerance file describes around
                        the layout (the file `fluxgate budget --tolerance` reads; the same
                        closed-form derivatives as the budget's linearised figure)

INPUT: a header, then a row per station, parted by the separator the header has most of: `,`,
`;` (a spreadsheet's in a locale with a decimal comma) or a tab; after `;` or a tab a number
may have a decimal comma (-8,269), and one with both `,` and `.` is not a number; a file keeps
to one decimal mark (after -8,269 the field 48.597 is a bad row). The same holds for solve,
simulate and calibrate with --profile.

OUTPUT (CSV), one row per input row: the columns the profile does not use (depth, time, station),
in their input order, then alpha,theta,phi,dip (degrees, empty where undefined), gtotal
(m/s2: the accelerometer vector's magnitude, the believed channels undone), btotal (nT: the
field the method recovers in the body frame), d_gtotal (mg), d_btotal (nT), d_dip (degrees),
each measured - reference, lim_gtotal, lim_btotal, lim_dip, status (pass, fail or undefined)
and reason (the failing checks, space-separated; why, when undefined).

EXIT STATUS: 0 when every station could be checked (passed or failed); 1 when some are
undefined (a bad row or readings without a magnitude or dip: the row keeps its place); 2 a
usage error (a bad option, profile, limits, tolerance or layout file, a header without the
profile's columns, a place WMM2025 does not cover). With --limits-from, a check the
tolerance does not move (the total gravity, for a file of fluxgate terms only) has an empty
limit and is not judged; a station whose tolerance moves none of the three checks has no
limits: undefined, said why.
"#;

/// `fluxgate emit --help`.
pub const EMIT: &str = r"fluxgate emit: a simulated sensor board's lines, as a live board writes them, for the sensor
as built (its layout, biases and scales: a hard-iron bias is a bias), with reading noise, held
still or tumbling. Pipe them into `fluxgate solve --format` (or the lab) to run the live
pipeline without hardware.

USAGE
    fluxgate emit --layout FILE --format motioncal|uni|csv --count N [--rate HZ]
                  [--noise S] [--motion still:ALPHA,THETA,PHI | tumble] [--seed N]
                  [--place LAT,LON,ALT_KM,DATE | --field-total NT --dip DEG [--gravity M_S2]]
                  [--profile P]

OPTIONS
    --layout FILE     the sensor as built (see fluxgate --help)
    --format F        motioncal: PJRC MotionCal's Raw:ax,ay,az,gx,gy,gz,mx,my,mz, integer
                      counts of 1/8192 g and 0.1 uT (the gyro written as 0);
                      uni: Uni:ax,ay,az,gx,gy,gz,mx,my,mz, floats in m/s2, rad/s and uT;
                      csv: a header, then rows under --profile (normalised by default)
                      The accelerometer lines carry specific force: at rest a board reads
                      +1 g upward, so ax,ay,az = -g (the model's gravity points down)
    --count N         lines to write (up to 1e8)
    --rate HZ         lines per second, paced in real time and flushed line by line
                      (0.001 to 1e6, default 100; 0: as fast as they can be written)
    --noise S         1 sigma per channel, a fraction of |G| and |M| (0 to 0.1; default 0),
                      seeded by --seed (default 1) and the line number
    --motion M        still:ALPHA,THETA,PHI (degrees), or tumble (default): alpha turns at
                      15 deg/s, phi at 40 deg/s, theta swings 5 to 175 deg every 40 s
    --place, --field-total NT --dip DEG [--gravity M_S2]
                      the field's strength and dip and gravity (default 50000 nT, 70 deg,
                      9.80665 m/s2)

EXIT STATUS: 0; 1 when writing fails; 2 a usage error.
";

/// `fluxgate report --help`.
pub const REPORT: &str = r#"fluxgate report: the design review's deliverable. One to eight candidate layouts side by side:
each one's tolerance budget (Monte Carlo beside the linearised figure, exactly what `fluxgate
budget` prints for the same inputs) and its ten largest contributions, p95 |dalpha| and
|dtheta| against theta in 5 degree bands, the bore and axial extent its three cores need, the
noise gain of the exact recovery and the condition number of K, drawings of the cores in the
housing; a comparison table with the best of each row marked; a verdict per requirement; the
inputs embedded verbatim and the commands that regenerate every number.

USAGE
    fluxgate report --candidate NAME=LAYOUT_FILE[,TOLERANCE_FILE] [--candidate ...]
                    --tolerance FILE --core LENGTH_MM,DIAMETER_MM [--requirements FILE]
                    [--method exact] [--theta LO:HI] [--dip DEG | --place LAT,LON,ALT_KM,DATE]
                    [--samples N] [--seed S] [--format html|json] [--output FILE] [--date D]

OPTIONS
    --candidate NAME=LAYOUT[,TOLERANCE]
                      a candidate: its layout file (as drawn, channel terms allowed) and its
                      tolerance file (default --tolerance); one to eight, names distinct
    --tolerance FILE  the default tolerance file (see fluxgate budget --help)
    --core L,D        the fluxgate cores' length and diameter, mm
    --requirements FILE
                      {"p95_abs_alpha": 0.5, "p95_abs_theta": 0.1, "rms_alpha": ...,
                       "max_abs_alpha": ..., "bore_mm": 30, "noise_gain": ...}: each a
                      maximum (degrees, mm), any subset
    --method M        exact (default), paper, nominal or orthogonal
    --theta LO:HI     the budget's inclinations (default 5:175)
    --dip DEG         the dip (default 70), or --place LAT,LON,ALT_KM,DATE: WMM2025's there
    --samples N       Monte Carlo trials per budget (default 20000), --seed S (default 1)
    --format F        html (default): one self-contained file, inline CSS and SVG, no script
                      and no reference outside it, print styles for A4 with a page per
                      candidate; json: the same numbers as data (docs/report.schema.json)
    --output FILE     write it there instead of stdout
    --date D          a date to print in it (none by default: the same inputs give the same
                      bytes)

EXIT STATUS: 0; 1 when writing fails; 2 a usage error (a file that does not parse, two
candidates with one name, an unknown requirement, more than eight candidates): nothing written.
"#;
