openapi: 3.1.0
info:
  title: FlexTune API
  version: 0.1.0
  summary: Vibration control of a flexible-joint SCARA, simulated over HTTP.
  description: |
    The REST API of `flextune serve`. It runs the scenarios of
    `docs/scenario-format.md` (the paper's model-based law MBC, rigid computed
    torque and feedforward + PD on the Adept Cobra S600 of Farah et al.),
    stores user presets, compares scenarios and sweeps their settings.

    Units are in the names (`duration_s`, `max_abs_ex_m`). JSON never carries
    NaN or infinity: a number that is not finite is `null`, and so is a time
    that never happened.

    Every error is `application/problem+json` (RFC 9457) with an `errors`
    array naming the field, the offending value and the limit it broke.

    Limits: request bodies at most 1 MiB (413); at most 2 x threads
    simulations running or queued at once (429, `Retry-After: 1`); each
    simulated law has a wall-clock budget (10 s by default, also when the
    scenario asks for more); each read and each write of a connection times
    out after 30 s.
  license:
    name: Proprietary
    identifier: LicenseRef-FlexTune
# No authentication: the server binds 127.0.0.1 by default and serves this machine only.
security: []
servers:
  - url: http://127.0.0.1:8080/api/v1
    description: "`flextune serve` with its defaults (loopback only)"
tags:
  - name: server
    description: Liveness.
  - name: laws
    description: The control laws (the law registry, core/include/flextune/law_registry.hpp).
  - name: robots
    description: Robot parameter files (presets/robots).
  - name: simulations
    description: Runs of scenarios, comparisons and sensitivity studies.
  - name: presets
    description: Stored scenarios; built-ins are read-only.
  - name: analysis
    description: Modal analysis.
  - name: live
    description: Live sessions over WebSocket (api/live-protocol.md).
  - name: identification
    description: The robot model from measurements (docs/identification.md).
paths:
  /health:
    get:
      tags: [server]
      operationId: getHealth
      summary: Liveness, and how busy the simulation workers are
      responses:
        "200":
          description: The server is up.
          content:
            application/json:
              schema: {$ref: "#/components/schemas/Health"}
              examples:
                idle: {$ref: "#/components/examples/Health"}
        "405": {$ref: "#/components/responses/MethodNotAllowed"}
  /robots:
    get:
      tags: [robots]
      operationId: listRobots
      summary: The robots the server knows
      responses:
        "200":
          description: Every valid robot file, by id.
          content:
            application/json:
              schema: {$ref: "#/components/schemas/RobotList"}
              examples:
                paper: {$ref: "#/components/examples/RobotList"}
        "405": {$ref: "#/components/responses/MethodNotAllowed"}
  /laws:
    get:
      tags: [laws]
      operationId: listLaws
      summary: The control laws the server can run (the law registry)
      description: >-
        Every law a scenario's laws[].law may name, with its label, where it
        comes from, its gain rule from tr5_s (eq9: kp, kd on an acceleration;
        eq10: Kp, Kd on a torque), what it measures, and its own parameters
        (laws[].parameters) with units, defaults and limits. noise: a
        non-zero value needs sampled timing.
      responses:
        "200":
          description: The law registry.
          content:
            application/json:
              schema: {$ref: "#/components/schemas/LawList"}
        "405": {$ref: "#/components/responses/MethodNotAllowed"}
  /robots/{id}:
    get:
      tags: [robots]
      operationId: getRobot
      summary: One robot's parameters (robot.schema.json)
      parameters:
        - name: id
          in: path
          required: true
          description: The robot's id.
          schema: {type: string, pattern: "^[a-z0-9-]{1,64}$"}
          example: scara-s600
      responses:
        "200":
          description: The robot file.
          content:
            application/json:
              schema: {$ref: "#/components/schemas/Robot"}
        "404": {$ref: "#/components/responses/NotFound"}
        "405": {$ref: "#/components/responses/MethodNotAllowed"}
  /robots/{id}/joint_positions:
    post:
      tags: [robots]
      operationId: robotJointPositions
      summary: Where a robot's joints and tip are at given joint angles
      description: >-
        The forward kinematics of a robot file (for a URDF robot, its KDL
        chain): for each pose of q_rad, a point on each joint's axis, then
        the tip, in the base frame (m); x and y, and z for a spatial robot
        (one whose tip can leave the x-y plane). What the page's top and
        side views draw at the cursor's time. At most 64 poses a request.
      parameters:
        - name: id
          in: path
          required: true
          description: The robot's id.
          schema: {type: string, pattern: "^[a-z0-9-]{1,64}$"}
          example: puma560
      requestBody:
        required: true
        content:
          application/json:
            schema:
              type: object
              required: [q_rad]
              properties:
                q_rad:
                  description: 1 to 64 poses, each one angle per joint (rad), |q| <= 200 pi.
                  type: array
                  minItems: 1
                  maxItems: 64
                  items: {type: array, items: {type: number}, minItems: 1, maxItems: 8}
            example: {q_rad: [[0, 0.7854, 3.1416, 0, 0.7854, 0]]}
      responses:
        "200":
          description: The points of each pose.
          content:
            application/json:
              schema:
                type: object
                additionalProperties: false
                required: [robot, spatial, points_m]
                properties:
                  robot: {type: string, description: The robot's id.}
                  spatial: {type: boolean, description: Whether each point has a z.}
                  points_m:
                    description: Per pose, each joint's point from the first, then the tip's (m).
                    type: array
                    items:
                      type: array
                      items: {type: array, minItems: 2, maxItems: 3, items: {type: number}}
        "400": {$ref: "#/components/responses/BadRequest"}
        "404": {$ref: "#/components/responses/NotFound"}
        "405": {$ref: "#/components/responses/MethodNotAllowed"}
        "422": {$ref: "#/components/responses/ValidationFailed"}
  /simulations:
    post:
      tags: [simulations]
      operationId: runSimulation
      summary: Runs every law of a scenario
      description: |
        The scenario runs on the worker pool. The response has each law's
        gains, metrics and (unless `points=0`) its time series, decimated to
        `points` samples per law evenly spread over the run (first and last
        included). The metrics are computed on the full series. A request
        the server answered before (the same scenario, query and format) is
        answered from a bounded cache of recent responses (64 MiB), marked
        `X-FlexTune-Cache: hit` (else `miss`); a run cut short by its
        wall-clock budget is not kept.
      parameters:
        - $ref: "#/components/parameters/Points"
        - name: format
          in: query
          required: false
          description: "`csv` gives the series as CSV (as does `Accept: text/csv`)."
          schema: {type: string, enum: [json, csv], default: json}
        - name: columns
          in: query
          required: false
          description: |
            JSON only: the series columns to return, comma-separated (`t_s` is
            always included), for a smaller response: the dashboard's preview
            asks for the columns it draws. Every column when absent; an
            unknown name is a 400 that lists the allowed ones.
          schema: {type: string, example: "e1_rad,e2_rad,ex_m,ey_m"}
        - name: check_convergence
          in: query
          required: false
          description: |
            `true`: every law runs a second time at ten times tighter
            integration (CVODE tolerances / 10, or 4 x the RK4 sub-steps),
            and each law result gets `convergence`: a verdict per metric
            (converged, below_resolution with an upper bound, or
            not_converged). The request counts as two runs per law against
            the work bound. The dashboard asks for it once the controls are
            idle and marks the numbers the check does not back.
          schema: {type: boolean, default: false}
      requestBody:
        required: true
        content:
          application/json:
            schema: {$ref: "#/components/schemas/Scenario"}
            examples:
              paper-table4: {$ref: "#/components/examples/PaperTable4Scenario"}
      responses:
        "200":
          description: The result of every law.
          content:
            application/json:
              schema: {$ref: "#/components/schemas/Result"}
              examples:
                metrics-only: {$ref: "#/components/examples/MbcResult"}
            text/csv:
              schema: {type: string}
              example: |
                t_s,law,qd1_rad,qd2_rad,q1_rad,q2_rad,qe1_rad,qe2_rad,qe_est1_rad,qe_est2_rad,deflection1_rad,deflection2_rad,xd_m,yd_m,x_m,y_m,ex_m,ey_m,e1_rad,e2_rad,torque1_N_m,torque2_N_m
                0,MBC,1.5707963267948966,-1.5707963267948966,1.5707963267948966,-1.5707963267948966,1.5707963267948966,-1.5707963267948966,1.5707963267948966,-1.5707963267948966,0,0,0.275019,0.324489,0.275019,0.324489,0,0,0,0,0,0
        "400": {$ref: "#/components/responses/BadRequest"}
        "405": {$ref: "#/components/responses/MethodNotAllowed"}
        "413": {$ref: "#/components/responses/BodyTooLarge"}
        "415": {$ref: "#/components/responses/UnsupportedMediaType"}
        "422": {$ref: "#/components/responses/ValidationFailed"}
        "429": {$ref: "#/components/responses/TooManySimulations"}
        "500": {$ref: "#/components/responses/InternalError"}
  /comparisons:
    post:
      tags: [simulations]
      operationId: runComparison
      summary: Runs several presets or scenarios and tabulates them (Table 4 columns)
      description: |
        One row per law of each scenario: max |ex| and max |ey| (mm), the
        gains, time to the precision band (s), final tip error (m), peak
        deflection per joint (mrad) and 5 % settling time (s).
        `format=bundle` gives one downloadable JSON document with the
        scenarios as run (robots inline), the full results with series, the
        table and its Markdown.
      parameters:
        - name: format
          in: query
          required: false
          description: "`json` (rows), `csv`, `markdown` (as `Accept: text/csv` or `text/markdown`), or `bundle`."
          schema: {type: string, enum: [json, csv, markdown, bundle], default: json}
        - $ref: "#/components/parameters/Points"
        - name: check_convergence
          in: query
          required: false
          description: |
            `true`: every law runs again at ten times tighter integration (as
            for `/simulations`); the Markdown reads `< bound` for integration
            noise and marks an unconverged number with `*`, with notes under
            each table, the bundle's results carry each law's
            `convergence`, and each row (json, csv) ends with its verdicts:
            `convergence` with `converged` and the names of the metrics
            `below_resolution` and `not_converged` (in CSV three more
            columns: `convergence` = converged | not converged, then the two
            lists joined by `;`). Counted as two runs per law against the
            work bound.
          schema: {type: boolean, default: false}
      requestBody:
        required: true
        content:
          application/json:
            schema: {$ref: "#/components/schemas/ComparisonRequest"}
            examples:
              two-presets: {$ref: "#/components/examples/ComparisonRequest"}
      responses:
        "200":
          description: The comparison.
          headers:
            Content-Disposition:
              description: "`attachment; filename=\"flextune-comparison.json\"` for format=bundle."
              schema: {type: string}
          content:
            application/json:
              schema:
                oneOf:
                  - $ref: "#/components/schemas/ComparisonTable"
                  - $ref: "#/components/schemas/ComparisonBundle"
              examples:
                table: {$ref: "#/components/examples/ComparisonTable"}
            text/csv:
              schema: {type: string}
              example: |
                scenario,label,law,status,max_abs_ex_mm,max_abs_ey_mm,kp1,kp2,kd1,kd2,time_to_precision_s,time_to_goal_precision_s,final_tip_error_m,peak_deflection1_mrad,peak_deflection2_mrad,settling_time_5pct_s
                paper-table4,MBC,mbc,ok,7.343081975808019e-07,3.784081381574822e-07,122500,122500,700,700,0,0.81500000000000006,1.1102230246251565e-16,0.12874626473102779,0.65766191453930922,0.67300000000000004
            text/markdown:
              schema: {type: string}
              example: |
                ### paper-table4

                | law | status | max \|ex\| (mm) | max \|ey\| (mm) | Kp | Kd | time to 1 um of goal (s) | final tip error (m) | peak deflection (mrad) | 5 % settling (s) |
                | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |
                | MBC | ok | 7.343e-07 | 3.784e-07 | 122500 | 700 | 0.815 | 1.110e-16 | 0.1287 / 0.6577 | 0.673 |
        "400": {$ref: "#/components/responses/BadRequest"}
        "404": {$ref: "#/components/responses/NotFound"}
        "405": {$ref: "#/components/responses/MethodNotAllowed"}
        "413": {$ref: "#/components/responses/BodyTooLarge"}
        "415": {$ref: "#/components/responses/UnsupportedMediaType"}
        "422": {$ref: "#/components/responses/ValidationFailed"}
        "429": {$ref: "#/components/responses/TooManySimulations"}
        "500": {$ref: "#/components/responses/InternalError"}
  /sensitivity:
    post:
      tags: [simulations]
      operationId: runSensitivity
      summary: Sweeps one setting, or searches the smallest tr5 that settles (Table 5)
      description: |
        `mode: sweep` runs the scenario at every value of `parameter` from
        `from` to `to` by `step` (at most 101 values), keeping only `law`
        when given. `mode: minimum_tr5` searches, for the one law `law`, the
        smallest response time tr5 (s) in [`tr5_min_s`, `tr5_max_s`] at which
        the tip still settles in the precision band (paper Table 5); with
        `parameter` it does so for each of at most 11 values.
        Parameters: model_error_percent.inertia | .stiffness | .damping |
        .friction (%), tr5_s (s), gains.kp, gains.kd, plant.motor_inertia_kg_m2
        (kg m^2), timing.rate_Hz (Hz), timing.delay_samples, or
        parameters.<name>: a law's own parameter (GET /api/v1/laws), set on
        the swept laws that have it (422 when none has it).
      requestBody:
        required: true
        content:
          application/json:
            schema: {$ref: "#/components/schemas/SensitivityRequest"}
            examples:
              damping-sweep: {$ref: "#/components/examples/SweepRequest"}
              minimum-tr5: {$ref: "#/components/examples/MinimumTr5Request"}
      responses:
        "200":
          description: The sweep's points, or one row per searched value.
          content:
            application/json:
              schema:
                oneOf:
                  - $ref: "#/components/schemas/SweepResult"
                  - $ref: "#/components/schemas/MinimumTr5Result"
        "400": {$ref: "#/components/responses/BadRequest"}
        "404": {$ref: "#/components/responses/NotFound"}
        "405": {$ref: "#/components/responses/MethodNotAllowed"}
        "413": {$ref: "#/components/responses/BodyTooLarge"}
        "415": {$ref: "#/components/responses/UnsupportedMediaType"}
        "422": {$ref: "#/components/responses/ValidationFailed"}
        "429": {$ref: "#/components/responses/TooManySimulations"}
        "500": {$ref: "#/components/responses/InternalError"}
  /analysis:
    post:
      tags: [analysis]
      operationId: analyzeLoop
      summary: Each law's closed loop linearised about a pose at rest; margins, stability maps, root loci
      description: |
        docs/analysis.md. The closed loop of every law (or `law`) is
        linearised about the move's goal at rest (or `point`): its poles with
        frequency, damping and the states they live in. Coulomb friction and
        encoder quantisation are left out (`modelling` says so). With
        `frequency_response`, the loop broken at each joint's motor torque
        (the other closed): L = -T / (1 + T) from 0.1 Hz to 5 kHz
        (continuous) or the Nyquist frequency (sampled), with gain, phase
        and disk margins when the closed loop is stable. `map` (one law):
        the least stable pole's Re(s) (1/s) or |z| over a grid of two
        settings, at most 200 x 200; `locus` (one law): the poles along one
        setting, at most 2000 values. Settings: those of /sensitivity.
      requestBody:
        required: true
        content:
          application/json:
            schema: {$ref: "#/components/schemas/AnalysisRequest"}
            examples:
              first-screen: {$ref: "#/components/examples/AnalysisRequest"}
              damping-map: {$ref: "#/components/examples/AnalysisMapRequest"}
      responses:
        "200":
          description: The linearised loops, and the map and locus asked for.
          content:
            application/json:
              schema: {$ref: "#/components/schemas/AnalysisResult"}
        "400": {$ref: "#/components/responses/BadRequest"}
        "404": {$ref: "#/components/responses/NotFound"}
        "405": {$ref: "#/components/responses/MethodNotAllowed"}
        "413": {$ref: "#/components/responses/BodyTooLarge"}
        "415": {$ref: "#/components/responses/UnsupportedMediaType"}
        "422": {$ref: "#/components/responses/ValidationFailed"}
        "429": {$ref: "#/components/responses/TooManySimulations"}
        "500": {$ref: "#/components/responses/InternalError"}
  /shapers:
    post:
      tags: [analysis]
      operationId: reportShapers
      summary: Each input shaper's modes, impulses, delay and robustness to a frequency error
      description: |
        docs/model.md section 4 (input shaping). For every law of the scenario
        (the body, as /simulations takes it) with an `input_shaper`: the two
        modes (paper eq. 4, motors locked) it is timed on, from the law's own
        model with its model errors at its tuning pose (tuning_pose_rad), and the same
        modes of the robot as simulated (no errors); its impulses and total
        delay; and Singer and Seering's residual vibration V (a ratio, 1 = an
        unshaped step's) against the ratio actual / design frequency at the
        101 points `frequency_ratios` (0.5 to 1.5 by 0.01) for each mode with
        the design damping ratio, plus V on each plant mode (its own
        frequency and damping). Laws without a shaper are left out (`index`
        is the law's place in the scenario). V is null where a mode is not
        underdamped. Fixed size, milliseconds: runs on an analysis slot.
      requestBody:
        required: true
        content:
          application/json:
            schema: {$ref: "#/components/schemas/Scenario"}
            examples:
              zv-with-stiffness-error: {$ref: "#/components/examples/ShapedScenario"}
      responses:
        "200":
          description: The shaped laws' reports.
          content:
            application/json:
              schema: {$ref: "#/components/schemas/ShaperReports"}
        "400": {$ref: "#/components/responses/BadRequest"}
        "405": {$ref: "#/components/responses/MethodNotAllowed"}
        "413": {$ref: "#/components/responses/BodyTooLarge"}
        "415": {$ref: "#/components/responses/UnsupportedMediaType"}
        "422": {$ref: "#/components/responses/ValidationFailed"}
        "429": {$ref: "#/components/responses/TooManySimulations"}
        "500": {$ref: "#/components/responses/InternalError"}
  /modal:
    get:
      tags: [analysis]
      operationId: getModal
      summary: Natural frequencies with the motors locked at a pose (paper eq. 4), one per joint
      parameters:
        - name: q2
          in: query
          required: false
          description: "Joint 2's angle (deg), in [-360, 360], the other joints at 0 (for the paper's two links, the elbow angle the modes depend on). One of q2 and pose is required; a one-joint robot takes pose."
          schema: {type: number, minimum: -360, maximum: 360}
          example: 30
        - name: pose
          in: query
          required: false
          description: "Every joint's angle (deg), comma-separated, one per joint of the robot, each in [-360, 360]; instead of q2."
          schema: {type: string, pattern: "^[-+0-9.eE]+(,[-+0-9.eE]+){0,7}$"}
          example: "0,30"
        - name: robot
          in: query
          required: false
          description: Robot id.
          schema: {type: string, pattern: "^[a-z0-9-]{1,64}$", default: scara-s600}
      responses:
        "200":
          description: The natural frequencies and mode shapes, one per joint.
          content:
            application/json:
              schema: {$ref: "#/components/schemas/Modal"}
              examples:
                q2-30: {$ref: "#/components/examples/Modal"}
        "400": {$ref: "#/components/responses/BadRequest"}
        "404": {$ref: "#/components/responses/NotFound"}
        "405": {$ref: "#/components/responses/MethodNotAllowed"}
  /identification/{kind}:
    post:
      tags: [identification]
      operationId: runIdentification
      summary: Identifies the robot model from measurements (paper sections 2.3 and 2.4)
      description: |
        The body is a CSV (formats, limits and examples in
        docs/identification.md). `geometric`: laser-tracker points of two
        circular motions (set,q1_rad,q2_rad,x_m,y_m,z_m) give L1 and L2;
        `dynamic`: encoder angles and motor currents along moves
        (motion,kind,t_s,q1_rad,q2_rad,i1_A,i2_A) give the base parameters
        of eq. 2 (alpha, beta, delta, Fv) and the dry friction Fs;
        `modal`: natural frequencies and damping ratios at several q2
        (q2_deg,f1_Hz,f2_Hz,zeta1,zeta2) give the joint stiffness (eq. 4)
        and damping (c = 2 zeta sqrt(k a)). The answer has every estimate
        with its standard deviation, residual statistics, the data of the
        fit and residual plots, and the identified robot: the base robot
        with the identified parameters replaced (`notes` says which). A CSV
        error names the line, the column, the value and the limit (422).
      parameters:
        - name: kind
          in: path
          required: true
          schema: {type: string, enum: [geometric, dynamic, modal]}
        - name: base
          in: query
          required: false
          description: Robot id giving every parameter the data do not identify.
          schema: {type: string, pattern: "^[a-z0-9-]{1,64}$", default: scara-s600}
        - name: id
          in: query
          required: false
          description: Id of the identified robot (default "<base>-identified").
          schema: {type: string, pattern: "^[a-z0-9-]{1,64}$"}
        - name: torque_constant_1
          in: query
          required: false
          description: "dynamic, required there: K1 of eq. 5, current to torque (N m/A)."
          schema: {type: number, minimum: 1.0e-9, maximum: 1000000}
        - name: torque_constant_2
          in: query
          required: false
          description: "dynamic, required there: K2 of eq. 5 (N m/A)."
          schema: {type: number, minimum: 1.0e-9, maximum: 1000000}
        - name: cutoff_Hz
          in: query
          required: false
          description: "dynamic: cut-off of the zero-phase Butterworth low-pass (Hz), below half the sample rate."
          schema: {type: number, default: 10}
        - name: order
          in: query
          required: false
          description: "dynamic: order of the Butterworth low-pass (2, 4, 6 or 8)."
          schema: {type: integer, default: 4}
        - name: min_speed_rad_per_s
          in: query
          required: false
          description: "dynamic: samples where a joint moves slower are left out of its equation (rad/s)."
          schema: {type: number, default: 0.05}
        - name: points
          in: query
          required: false
          description: "dynamic: points per plotted series (evenly spread, first and last kept)."
          schema: {type: integer, minimum: 2, maximum: 20000, default: 400}
      requestBody:
        required: true
        content:
          text/csv:
            schema: {type: string}
            examples:
              paper-table1:
                summary: The paper's Table 1 (docs/identification/paper-table1.csv), for kind modal
                value: "q2_deg,f1_Hz,f2_Hz,zeta1,zeta2\n0,20.33,81.96,0.0951,0.0218\n45,24,80,,\n90,31.98,75.01,,\n"
      responses:
        "200":
          description: The estimates, the fit, its residuals and the identified robot.
          content:
            application/json:
              schema: {$ref: "#/components/schemas/IdentificationResult"}
              examples:
                paper-table1: {$ref: "#/components/examples/ModalIdentification"}
        "400": {$ref: "#/components/responses/BadRequest"}
        "404": {$ref: "#/components/responses/NotFound"}
        "405": {$ref: "#/components/responses/MethodNotAllowed"}
        "413": {$ref: "#/components/responses/BodyTooLarge"}
        "415":
          description: The body is not text/csv.
          content:
            application/problem+json:
              schema: {$ref: "#/components/schemas/Problem"}
        "422": {$ref: "#/components/responses/ValidationFailed"}
        "429": {$ref: "#/components/responses/TooManySimulations"}
        "500": {$ref: "#/components/responses/InternalError"}
  /live:
    get:
      tags: [live]
      operationId: openLiveSession
      summary: Open a live session (WebSocket upgrade)
      description: |
        Upgrades the connection to a WebSocket that runs the laws of a
        scenario together at a chosen pace and streams their samples: the
        messages are specified in `api/live-protocol.md` (version 1). A
        browser's `Origin` must be the page's own or one given with
        `flextune serve --allow-origin`; at most `--max-live-sessions`
        (default 32) sessions are open at once.
      parameters:
        - name: Upgrade
          in: header
          required: true
          description: "Must be `websocket` (with `Connection: Upgrade` and the RFC 6455 key and version)."
          schema: {type: string, enum: [websocket]}
      responses:
        "101":
          description: Switching Protocols; the connection is now a live session.
        "403":
          description: A page from another origin.
          content:
            application/problem+json:
              schema: {$ref: "#/components/schemas/Problem"}
        "426":
          description: A plain HTTP request; the endpoint speaks WebSocket only.
          content:
            application/problem+json:
              schema: {$ref: "#/components/schemas/Problem"}
        "503":
          description: Every live-session place is taken; retry after the seconds in Retry-After.
          headers:
            Retry-After:
              description: Seconds to wait.
              schema: {type: integer}
          content:
            application/problem+json:
              schema: {$ref: "#/components/schemas/Problem"}
  /presets:
    get:
      tags: [presets]
      operationId: listPresets
      summary: Built-in presets (read-only) and the user's
      responses:
        "200":
          description: Every preset with its ETag.
          content:
            application/json:
              schema: {$ref: "#/components/schemas/PresetList"}
              examples:
                some: {$ref: "#/components/examples/PresetList"}
        "405": {$ref: "#/components/responses/MethodNotAllowed"}
  /presets/{name}:
    parameters:
      - $ref: "#/components/parameters/PresetName"
    get:
      tags: [presets]
      operationId: getPreset
      summary: One preset, as stored
      parameters:
        - name: If-None-Match
          in: header
          required: false
          description: An ETag; 304 when the preset still has it.
          schema: {type: string}
      responses:
        "200":
          description: The scenario document.
          headers:
            ETag: {$ref: "#/components/headers/ETag"}
          content:
            application/json:
              schema: {$ref: "#/components/schemas/Scenario"}
              examples:
                paper-table4: {$ref: "#/components/examples/PaperTable4Scenario"}
        "304":
          description: Not modified since the ETag in If-None-Match.
        "400": {$ref: "#/components/responses/BadRequest"}
        "404": {$ref: "#/components/responses/NotFound"}
    put:
      tags: [presets]
      operationId: putPreset
      summary: Creates or replaces a user preset
      description: |
        The scenario is validated first (422 with every issue; nothing is
        written). It is stored under the data folder, written atomically
        (temporary file, fsync, rename, fsync of the folder). Send the ETag
        you read in If-Match to replace only what you read (412 otherwise),
        or `If-None-Match: *` to create only.
      parameters:
        - $ref: "#/components/parameters/IfMatch"
        - name: If-None-Match
          in: header
          required: false
          description: "`*`: create only (412 when the preset exists)."
          schema: {type: string}
      requestBody:
        required: true
        content:
          application/json:
            schema: {$ref: "#/components/schemas/Scenario"}
            examples:
              paper-table4: {$ref: "#/components/examples/PaperTable4Scenario"}
      responses:
        "200":
          description: Replaced.
          headers:
            ETag: {$ref: "#/components/headers/ETag"}
          content:
            application/json:
              schema: {$ref: "#/components/schemas/PresetSaved"}
        "201":
          description: Created.
          headers:
            ETag: {$ref: "#/components/headers/ETag"}
            Location:
              description: The preset's URL.
              schema: {type: string}
          content:
            application/json:
              schema: {$ref: "#/components/schemas/PresetSaved"}
              examples:
                saved: {$ref: "#/components/examples/PresetSaved"}
        "400": {$ref: "#/components/responses/BadRequest"}
        "409": {$ref: "#/components/responses/BuiltInPreset"}
        "412": {$ref: "#/components/responses/PreconditionFailed"}
        "413": {$ref: "#/components/responses/BodyTooLarge"}
        "415": {$ref: "#/components/responses/UnsupportedMediaType"}
        "422": {$ref: "#/components/responses/ValidationFailed"}
        "500": {$ref: "#/components/responses/InternalError"}
        "503":
          description: The server was started without a data folder.
          content:
            application/problem+json:
              schema: {$ref: "#/components/schemas/Problem"}
    delete:
      tags: [presets]
      operationId: deletePreset
      summary: Deletes a user preset
      parameters:
        - $ref: "#/components/parameters/IfMatch"
      responses:
        "204":
          description: Deleted.
        "400": {$ref: "#/components/responses/BadRequest"}
        "404": {$ref: "#/components/responses/NotFound"}
        "409": {$ref: "#/components/responses/BuiltInPreset"}
        "412": {$ref: "#/components/responses/PreconditionFailed"}
        "500": {$ref: "#/components/responses/InternalError"}
components:
  parameters:
    Points:
      name: points
      in: query
      required: false
      description: Samples per law in the returned series (0 = metrics only).
      schema: {type: integer, minimum: 0, maximum: 20000, default: 500}
    PresetName:
      name: name
      in: path
      required: true
      description: The preset's name.
      schema: {type: string, pattern: "^[a-z0-9-]{1,64}$"}
      example: my-tuning
    IfMatch:
      name: If-Match
      in: header
      required: false
      description: The ETag the change is based on; 412 when the preset has another.
      schema: {type: string}
      example: '"5b0e2f1c9a7d3e48"'
  headers:
    ETag:
      description: A strong entity tag, the quoted 64-bit FNV-1a hash of the stored bytes.
      schema: {type: string}
  schemas:
    Scenario:
      $ref: "schemas/scenario.schema.json"
    Result:
      $ref: "schemas/result.schema.json"
    Robot:
      $ref: "schemas/robot.schema.json"
    LawResult:
      $ref: "schemas/result.schema.json#/$defs/law_result"
    NumberOrNull:
      description: A finite number, or null.
      type: [number, "null"]
    Pair:
      description: Joint 1 then joint 2; each finite or null.
      type: array
      minItems: 2
      maxItems: 2
      items: {$ref: "#/components/schemas/NumberOrNull"}
    Problem:
      description: RFC 9457 problem details, with the broken rules in `errors`.
      type: object
      required: [type, title, status, detail, errors]
      properties:
        type: {type: string, description: "A URN naming the kind of problem, e.g. urn:flextune:problem:validation-failed."}
        title: {type: string, description: The HTTP reason phrase.}
        status: {type: integer, description: The HTTP status.}
        detail: {type: string, description: "What went wrong, for a person."}
        instance: {type: string, description: The request target.}
        errors:
          type: array
          items:
            type: object
            additionalProperties: false
            required: [field, value, limit]
            properties:
              field: {type: string, description: "The input at fault: a JSON path (\"laws[1].tr5_s\"), a query parameter or a header."}
              value: {type: string, description: The offending value as text.}
              limit: {type: string, description: The rule it broke.}
    Estimate:
      description: One identified parameter (SI units, the unit in the name) and its standard deviation, from cov = sigma^2 (W^T W)^-1.
      type: object
      additionalProperties: false
      required: [name, value, sigma]
      properties:
        name: {type: string}
        value: {$ref: "#/components/schemas/NumberOrNull"}
        sigma: {$ref: "#/components/schemas/NumberOrNull"}
    ResidualStatistics:
      description: Statistics of a set of residuals, in the unit of the field that holds them.
      type: object
      additionalProperties: false
      required: [count, mean, standard_deviation, mean_abs, rms, max_abs]
      properties:
        count: {type: integer, minimum: 0}
        mean: {$ref: "#/components/schemas/NumberOrNull"}
        standard_deviation: {$ref: "#/components/schemas/NumberOrNull"}
        mean_abs: {$ref: "#/components/schemas/NumberOrNull"}
        rms: {$ref: "#/components/schemas/NumberOrNull"}
        max_abs: {$ref: "#/components/schemas/NumberOrNull"}
    IdentificationResult:
      description: |
        Common to every kind: kind, estimates, base_robot, robot, notes.
        geometric adds plane, frame_angle_rad, circles (centre, radius, the
        points in plane coordinates and their residuals, m), validation
        (statistics_m and each point's measured and model position, m) and
        circle_point_errors_m. dynamic adds dry_friction_estimates,
        settings, equations, condition_number, residual_N_m (joint1,
        joint2, all, filtered) and traces (per motion: t_s and the
        measured, filtered and model torques of each joint, N m, thinned to
        `points`). modal adds rows (q2_deg, measured_Hz, fitted_Hz),
        residual_Hz and damping (q2_deg and a11, a22 where c was taken).
      type: object
      required: [kind, estimates, base_robot, robot, notes]
      properties:
        kind: {type: string, enum: [geometric, dynamic, modal]}
        estimates: {type: array, items: {$ref: "#/components/schemas/Estimate"}}
        dry_friction_estimates: {type: array, items: {$ref: "#/components/schemas/Estimate"}}
        base_robot: {type: string}
        robot: {$ref: "#/components/schemas/Robot"}
        notes: {type: array, items: {type: string}}
        warnings:
          description: An ill-conditioned or ambiguous fit, in words (modal; empty when none).
          type: array
          items: {type: string}
        residual_Hz: {$ref: "#/components/schemas/ResidualStatistics"}
        rows:
          type: array
          items:
            type: object
            additionalProperties: false
            required: [q2_deg, measured_Hz, fitted_Hz]
            properties:
              q2_deg: {type: number}
              measured_Hz: {$ref: "#/components/schemas/Pair"}
              fitted_Hz: {$ref: "#/components/schemas/Pair"}
        residual_N_m:
          type: object
          additionalProperties: {$ref: "#/components/schemas/ResidualStatistics"}
        damping:
          type: object
          properties:
            q2_deg: {type: number}
            inertia_kg_m2: {$ref: "#/components/schemas/Pair"}
        plane: {type: object, description: "origin_m, unit normal (tracker frame) and rms_distance_m of the fitted plane."}
        frame_angle_rad: {$ref: "#/components/schemas/NumberOrNull"}
        circles: {type: array, items: {type: object}}
        validation: {type: object}
        circle_point_errors_m: {$ref: "#/components/schemas/ResidualStatistics"}
        settings: {type: object}
        equations: {type: integer, minimum: 0}
        condition_number: {$ref: "#/components/schemas/NumberOrNull"}
        traces:
          type: array
          items:
            type: object
            required: [motion, kind, t_s, measured1_N_m, measured2_N_m, model1_N_m, model2_N_m]
            properties:
              motion: {type: integer}
              kind: {type: string, enum: [low_speed, fast]}
              t_s: {type: array, items: {$ref: "#/components/schemas/NumberOrNull"}}
    Health:
      type: object
      additionalProperties: false
      required: [status, version, simulations_in_progress, max_concurrent_simulations, open_connections, max_connections]
      properties:
        status: {const: ok}
        version: {type: string}
        simulations_in_progress: {type: integer, minimum: 0}
        max_concurrent_simulations: {type: integer, minimum: 1}
        live_sessions: {type: integer, minimum: 0, description: "live (WebSocket) sessions open"}
        max_live_sessions: {type: integer, minimum: 1}
        live_laws_computing: {type: integer, minimum: 0, description: "laws of live runs being computed, on the live pool"}
        live_laws_waiting: {type: integer, minimum: 0, description: "laws of live runs waiting for a live worker"}
        live_workers: {type: integer, minimum: 1, description: "threads of the live pool (separate from the REST workers)"}
        request_budget_s: {type: number, minimum: 0, description: "wall-clock budget of one REST request, all its runs together (s); 0: none"}
        open_connections:
          type: integer
          minimum: 0
          description: HTTP and live connections open now (this one included; 0 when called without a connection).
        max_connections:
          type: integer
          minimum: 1
          description: The cap (flextune serve --max-connections); a connection over it is answered 503.
    RobotList:
      type: object
      additionalProperties: false
      required: [robots]
      properties:
        robots:
          type: array
          items:
            type: object
            additionalProperties: false
            required: [id, name]
            properties:
              id: {type: string}
              name: {type: string}
    LawList:
      type: object
      additionalProperties: false
      required: [laws]
      properties:
        laws:
          type: array
          items:
            type: object
            additionalProperties: false
            required: [name, label, summary, source, gain_rule, gain_units, sensors, parameters]
            properties:
              name: {enum: [mbc, rigid, feedforward_pd, composite, torque_feedback, flatness]}
              label: {type: string}
              summary: {type: string}
              source: {type: string}
              gain_rule: {enum: [eq9, eq10]}
              gain_units:
                type: object
                additionalProperties: false
                required: [kp, kd]
                properties: {kp: {type: string}, kd: {type: string}}
              sensors: {enum: [motor, motor_and_link, motor_and_torque]}
              parameters:
                type: array
                items:
                  type: object
                  additionalProperties: false
                  required: [name, unit, default, min, max, description, noise]
                  properties:
                    name: {type: string}
                    unit: {type: string, description: "empty for a ratio"}
                    default: {type: number}
                    min: {type: number}
                    max: {type: number}
                    description: {type: string}
                    noise: {type: boolean}
    Modal:
      type: object
      additionalProperties: false
      required: [robot, pose_deg, frequencies_Hz, mode_shapes]
      properties:
        robot: {type: string}
        q2_deg: {type: number, description: "Joint 2's angle (deg); absent for a one-joint robot."}
        pose_deg:
          description: The pose the modes are at, one angle per joint (deg).
          type: array
          minItems: 1
          maxItems: 8
          items: {type: number}
        frequencies_Hz:
          description: Ascending natural frequencies (Hz), one per joint; each finite or null.
          type: array
          minItems: 1
          maxItems: 8
          items: {$ref: "#/components/schemas/NumberOrNull"}
        mode_shapes:
          description: Link-angle mode shapes, unit norm, one per frequency, each one entry per joint.
          type: array
          minItems: 1
          maxItems: 8
          items:
            type: array
            minItems: 1
            maxItems: 8
            items: {$ref: "#/components/schemas/NumberOrNull"}
    PresetList:
      type: object
      additionalProperties: false
      required: [presets]
      properties:
        presets:
          type: array
          items:
            type: object
            additionalProperties: false
            required: [name, builtin, etag, description]
            properties:
              name: {type: string, pattern: "^[a-z0-9-]{1,64}$"}
              builtin: {type: boolean, description: "true: from presets/, read-only."}
              etag: {type: string}
              description: {type: string}
    PresetSaved:
      type: object
      additionalProperties: false
      required: [name, builtin, etag]
      properties:
        name: {type: string}
        builtin: {const: false}
        etag: {type: string}
    ComparisonRequest:
      type: object
      additionalProperties: false
      required: [scenarios]
      properties:
        scenarios:
          description: Preset names or inline scenarios, 1 to 8.
          type: array
          minItems: 1
          maxItems: 8
          items:
            oneOf:
              - {type: string, pattern: "^[a-z0-9-]{1,64}$"}
              - {$ref: "#/components/schemas/Scenario"}
    ComparisonRow:
      type: object
      additionalProperties: false
      required: [scenario, label, law, status, max_abs_ex_mm, max_abs_ey_mm, kp, kd, time_to_precision_s,
                 time_to_goal_precision_s, final_tip_error_m, peak_deflection_mrad, settling_time_5pct_s]
      properties:
        scenario: {type: string}
        label: {type: string}
        law: {enum: [mbc, rigid, feedforward_pd, composite, torque_feedback, flatness]}
        status: {enum: [ok, diverged]}
        max_abs_ex_mm: {$ref: "#/components/schemas/NumberOrNull"}
        max_abs_ey_mm: {$ref: "#/components/schemas/NumberOrNull"}
        kp: {$ref: "#/components/schemas/Pair"}
        kd: {$ref: "#/components/schemas/Pair"}
        time_to_precision_s: {$ref: "#/components/schemas/NumberOrNull"}
        time_to_goal_precision_s:
          $ref: "#/components/schemas/NumberOrNull"
          description: "Table 4's time for 1 um: when the tip last leaves the precision band around the goal (not the reference)."
        final_tip_error_m: {$ref: "#/components/schemas/NumberOrNull"}
        peak_deflection_mrad: {$ref: "#/components/schemas/Pair"}
        settling_time_5pct_s: {$ref: "#/components/schemas/NumberOrNull"}
        convergence:
          description: "With check_convergence=true only: the row's verdicts, by the result's metric names (e.g. max_abs_ex_m, peak_deflection_rad[1])."
          type: object
          additionalProperties: false
          required: [converged, below_resolution, not_converged]
          properties:
            converged: {type: boolean}
            below_resolution: {type: array, items: {type: string}}
            not_converged: {type: array, items: {type: string}}
    ComparisonTable:
      type: object
      additionalProperties: false
      required: [rows]
      properties:
        rows:
          type: array
          items: {$ref: "#/components/schemas/ComparisonRow"}
    ComparisonBundle:
      type: object
      additionalProperties: false
      required: [kind, version, scenarios, results, table, markdown]
      properties:
        kind: {const: flextune-comparison-bundle}
        version: {const: 1}
        scenarios:
          type: array
          items: {$ref: "#/components/schemas/Scenario"}
        results:
          type: array
          items: {$ref: "#/components/schemas/Result"}
        table:
          type: array
          items: {$ref: "#/components/schemas/ComparisonRow"}
        markdown: {type: string}
    SensitivityRequest:
      type: object
      additionalProperties: false
      required: [scenario]
      properties:
        scenario:
          oneOf:
            - {type: string, pattern: "^[a-z0-9-]{1,64}$"}
            - {$ref: "#/components/schemas/Scenario"}
        mode: {enum: [sweep, minimum_tr5], default: sweep}
        law: {type: string, description: "A law's label or name; required for minimum_tr5 when the scenario has several."}
        parameter: {type: string, description: The setting to vary (see the operation).}
        from: {type: number}
        to: {type: number}
        step: {type: number, exclusiveMinimum: 0}
        tr5_min_s: {type: number, default: 0.005, description: Lower end of the tr5 bracket (s).}
        tr5_max_s: {type: number, default: 1.0, description: Upper end of the tr5 bracket (s).}
    SweepResult:
      type: object
      additionalProperties: false
      required: [mode, parameter, points]
      properties:
        mode: {const: sweep}
        parameter: {type: string}
        points:
          type: array
          items:
            type: object
            additionalProperties: false
            required: [value, laws]
            properties:
              value: {type: number}
              laws:
                type: array
                items: {$ref: "#/components/schemas/LawResult"}
    MinimumTr5Result:
      type: object
      additionalProperties: false
      required: [mode, parameter, rows]
      properties:
        mode: {const: minimum_tr5}
        parameter: {type: [string, "null"]}
        rows:
          type: array
          items:
            type: object
            additionalProperties: false
            required: [value, found, tr5_s, largest_unsettled_tr5_s, simulations, non_monotone, poles_checked, at_minimum]
            properties:
              value: {$ref: "#/components/schemas/NumberOrNull"}
              found: {type: boolean, description: "false: unsettled even at tr5_max_s."}
              tr5_s: {$ref: "#/components/schemas/NumberOrNull"}
              largest_unsettled_tr5_s: {type: number}
              simulations: {type: integer}
              non_monotone: {type: boolean}
              poles_checked:
                type: boolean
                description: "true: a tr5 passed only if the loop linearised at the goal is stable too (no Coulomb friction; docs/analysis.md)."
              at_minimum: {$ref: "#/components/schemas/LawResult"}
    MapAxis:
      type: object
      additionalProperties: false
      required: [parameter, from, to, points]
      properties:
        parameter: {type: string, description: "A setting of /sensitivity, e.g. tr5_s or model_error_percent.damping."}
        from: {type: number}
        to: {type: number}
        points: {type: integer, minimum: 2, description: "At most 200 on a map axis, 2000 on a locus."}
        log: {type: boolean, default: false, description: "Log-spaced (from and to > 0)."}
    AnalysisRequest:
      type: object
      additionalProperties: false
      required: [scenario]
      properties:
        scenario:
          oneOf:
            - {type: string, pattern: "^[a-z0-9-]{1,64}$"}
            - {$ref: "#/components/schemas/Scenario"}
        law: {type: string, description: "A law's label or name; required with map or locus when the scenario has several."}
        point:
          description: Where to linearise, at rest (at most one key); default the move's goal.
          type: object
          additionalProperties: false
          properties:
            q2_rad: {type: number, description: The goal with this elbow angle (rad).}
            move_time_s: {type: number, description: The move's desired pose at this time (s).}
            pose_rad: {type: array, items: {type: number}, minItems: 1, maxItems: 8, description: One angle per joint of the robot (rad).}
        frequency_response:
          oneOf:
            - {type: boolean}
            - type: object
              additionalProperties: false
              properties:
                joints: {type: array, items: {type: integer, minimum: 1, maximum: 8}, minItems: 1, maxItems: 8, description: "Joints of the robot (1-based) to break the loop at; default every joint."}
                from_Hz: {type: number, default: 0.1}
                to_Hz: {type: number, default: 0, description: "0: 5 kHz (continuous) or the Nyquist frequency (sampled)."}
                points: {type: integer, minimum: 10, maximum: 5000, default: 400}
        map:
          type: object
          additionalProperties: false
          required: [x, y]
          properties:
            x: {$ref: "#/components/schemas/MapAxis"}
            y: {$ref: "#/components/schemas/MapAxis"}
        locus: {$ref: "#/components/schemas/MapAxis"}
        matrix: {type: boolean, default: false, description: Include the state (or one-tick transition) matrix.}
    ComplexOrNull:
      description: "[real, imaginary], or null."
      oneOf:
        - type: array
          items: {$ref: "#/components/schemas/NumberOrNull"}
          minItems: 2
          maxItems: 2
        - {type: "null"}
    LinearisedLaw:
      type: object
      required: [law, timing, tick_s, pose_rad, stable, stability_measure, equilibrium_residual, modelling, states, poles, loops]
      properties:
        law: {type: string}
        timing: {enum: [continuous, sampled]}
        tick_s: {$ref: "#/components/schemas/NumberOrNull"}
        pose_rad: {type: array, items: {$ref: "#/components/schemas/NumberOrNull"}}
        stable: {type: boolean}
        stability_measure:
          description: "The largest Re(s) (1/s), or sampled the largest |z|."
          $ref: "#/components/schemas/NumberOrNull"
        equilibrium_residual: {$ref: "#/components/schemas/NumberOrNull"}
        modelling: {type: array, items: {type: string}}
        states: {type: array, items: {type: string}}
        poles:
          type: array
          items:
            type: object
            required: [s, z, at_origin, frequency_Hz, damping_ratio, stable, dominant_states]
            properties:
              s: {$ref: "#/components/schemas/ComplexOrNull"}
              z: {$ref: "#/components/schemas/ComplexOrNull"}
              at_origin: {type: boolean}
              frequency_Hz: {$ref: "#/components/schemas/NumberOrNull"}
              damping_ratio: {$ref: "#/components/schemas/NumberOrNull"}
              stable: {type: boolean}
              dominant_states:
                type: array
                items:
                  type: object
                  properties:
                    state: {type: string}
                    share: {$ref: "#/components/schemas/NumberOrNull"}
        matrix: {type: array, items: {type: array, items: {$ref: "#/components/schemas/NumberOrNull"}}}
        loops:
          type: array
          items:
            type: object
            required: [joint, timing, frequencies_Hz, magnitude_dB, phase_deg, margins]
            properties:
              joint: {enum: [1, 2]}
              timing: {enum: [continuous, sampled]}
              frequencies_Hz: {type: array, items: {$ref: "#/components/schemas/NumberOrNull"}}
              magnitude_dB: {type: array, items: {$ref: "#/components/schemas/NumberOrNull"}}
              phase_deg: {type: array, items: {$ref: "#/components/schemas/NumberOrNull"}}
              margins:
                type: object
                description: Null margins where there is no crossover, or the closed loop is unstable.
                properties:
                  closed_loop_stable: {type: boolean}
                  gain_margin_dB: {$ref: "#/components/schemas/NumberOrNull"}
                  phase_crossover_Hz: {$ref: "#/components/schemas/NumberOrNull"}
                  phase_margin_deg: {$ref: "#/components/schemas/NumberOrNull"}
                  gain_crossover_Hz: {$ref: "#/components/schemas/NumberOrNull"}
                  phase_crossovers_Hz: {type: array, items: {$ref: "#/components/schemas/NumberOrNull"}}
                  gain_crossovers_Hz: {type: array, items: {$ref: "#/components/schemas/NumberOrNull"}}
                  disk_margin: {$ref: "#/components/schemas/NumberOrNull"}
                  disk_margin_Hz: {$ref: "#/components/schemas/NumberOrNull"}
                  disk_gain_margin_dB: {$ref: "#/components/schemas/NumberOrNull"}
                  disk_phase_margin_deg: {$ref: "#/components/schemas/NumberOrNull"}
    AnalysisResult:
      type: object
      required: [scenario, laws]
      properties:
        scenario: {type: string}
        laws: {type: array, items: {$ref: "#/components/schemas/LinearisedLaw"}}
        map:
          type: object
          required: [law, x, y, timing, boundary, measure]
          properties:
            law: {type: string}
            x: {type: object}
            y: {type: object}
            timing: {enum: [continuous, sampled]}
            boundary: {type: number, description: "0 (continuous: Re(s)) or 1 (sampled: |z|); stable below it."}
            measure:
              description: Rows over y, each over x; null where the loop has no solution at rest.
              type: array
              items: {type: array, items: {$ref: "#/components/schemas/NumberOrNull"}}
        locus:
          type: object
          required: [parameter, values, points]
          properties:
            parameter: {type: string}
            values: {type: array, items: {$ref: "#/components/schemas/NumberOrNull"}}
            points: {type: array, items: {type: object}}
    ShaperMode:
      type: object
      additionalProperties: false
      required: [frequency_Hz, damping_ratio]
      properties:
        frequency_Hz: {$ref: "#/components/schemas/NumberOrNull"}
        damping_ratio: {$ref: "#/components/schemas/NumberOrNull"}
    ShaperReports:
      type: object
      additionalProperties: false
      required: [scenario, frequency_ratios, laws]
      properties:
        scenario: {type: string}
        frequency_ratios:
          description: Actual / design frequency, 0.5 to 1.5 by 0.01 (101 values); the x of every `vibration`.
          type: array
          minItems: 101
          maxItems: 101
          items: {type: number}
        laws:
          type: array
          items:
            type: object
            additionalProperties: false
            required: [index, label, law, type, modes, vibration_tolerance, pose, tuning_pose_rad, delay_s, impulses, mode_reports]
            properties:
              index: {type: integer, minimum: 0, description: "The law's place in the scenario's laws (0-based)."}
              label: {type: string}
              law: {type: string, description: "The law's JSON name (GET /laws)."}
              type: {enum: [zv, zvd, ei]}
              modes: {enum: [both, first], description: "Whether the shaper is timed on both modes or the first."}
              vibration_tolerance: {$ref: "#/components/schemas/NumberOrNull"}
              pose: {enum: [start, goal, scheduled], description: "Where the shaper is tuned (input_shaper.pose); a scheduled one is reported at the goal, whose impulses end the move."}
              tuning_pose_rad: {type: array, items: {$ref: "#/components/schemas/NumberOrNull"}, minItems: 1, maxItems: 8, description: One angle per joint (rad).}
              delay_s: {$ref: "#/components/schemas/NumberOrNull", description: "The last impulse's time: the delay the shaper adds (s)."}
              impulses:
                type: array
                items:
                  type: object
                  additionalProperties: false
                  required: [amplitude, delay_s]
                  properties:
                    amplitude: {$ref: "#/components/schemas/NumberOrNull"}
                    delay_s: {$ref: "#/components/schemas/NumberOrNull"}
              mode_reports:
                description: The two lowest modes of the law's arm (the one mode of a one-joint arm).
                type: array
                minItems: 1
                maxItems: 2
                items:
                  type: object
                  additionalProperties: false
                  required: [mode, design, plant, plant_frequency_ratio, plant_vibration, vibration]
                  properties:
                    mode: {type: integer, enum: [1, 2]}
                    design: {$ref: "#/components/schemas/ShaperMode", description: "The mode of the law's model the shaper is timed on."}
                    plant: {$ref: "#/components/schemas/ShaperMode", description: "The same mode of the robot as simulated."}
                    plant_frequency_ratio: {$ref: "#/components/schemas/NumberOrNull", description: "Plant / design frequency."}
                    plant_vibration: {$ref: "#/components/schemas/NumberOrNull", description: "V on the plant's mode (ratio)."}
                    vibration:
                      description: V (ratio) at each of `frequency_ratios`, with the design damping ratio.
                      type: array
                      minItems: 101
                      maxItems: 101
                      items: {$ref: "#/components/schemas/NumberOrNull"}
  responses:
    BadRequest:
      description: Malformed JSON, a bad query parameter or a bad name.
      content:
        application/problem+json:
          schema: {$ref: "#/components/schemas/Problem"}
          examples:
            bad-json: {$ref: "#/components/examples/BadJsonProblem"}
    NotFound:
      description: No such resource.
      content:
        application/problem+json:
          schema: {$ref: "#/components/schemas/Problem"}
    MethodNotAllowed:
      description: The resource does not allow this method (see Allow).
      headers:
        Allow:
          description: The allowed methods.
          schema: {type: string}
      content:
        application/problem+json:
          schema: {$ref: "#/components/schemas/Problem"}
    BuiltInPreset:
      description: Built-in presets are read-only.
      content:
        application/problem+json:
          schema: {$ref: "#/components/schemas/Problem"}
    PreconditionFailed:
      description: If-Match or If-None-Match did not hold (someone else changed the preset).
      content:
        application/problem+json:
          schema: {$ref: "#/components/schemas/Problem"}
    BodyTooLarge:
      description: The body is over 1 MiB.
      content:
        application/problem+json:
          schema: {$ref: "#/components/schemas/Problem"}
    UnsupportedMediaType:
      description: The body is not application/json.
      content:
        application/problem+json:
          schema: {$ref: "#/components/schemas/Problem"}
    ValidationFailed:
      description: The input is well-formed but breaks a rule; `errors` has every issue.
      content:
        application/problem+json:
          schema: {$ref: "#/components/schemas/Problem"}
          examples:
            out-of-range: {$ref: "#/components/examples/ValidationProblem"}
    TooManySimulations:
      description: All simulation slots are busy; retry after the seconds in Retry-After.
      headers:
        Retry-After:
          description: Seconds to wait.
          schema: {type: integer}
      content:
        application/problem+json:
          schema: {$ref: "#/components/schemas/Problem"}
    InternalError:
      description: A fault of the server (the log has the details).
      content:
        application/problem+json:
          schema: {$ref: "#/components/schemas/Problem"}
  examples:
    ShapedScenario:
      summary: Feedforward + PD shaped by ZV on both modes, its model's stiffness 10 % high
      value:
        name: zv-stiffness-error
        robot: scara-s600
        move: {space: joint, start: [1.5707963267948966, -1.5707963267948966], goal: [2.356194490192345, -1.0]}
        timing: {mode: continuous}
        model_error_percent: {stiffness: 10}
        laws:
          - {law: feedforward_pd, label: "Feedforward + PD, ZV", tr5_s: 0.103, input_shaper: {type: zv}}
    AnalysisRequest:
      value: {scenario: paper-claim, frequency_response: {joints: [1], points: 200}}
    AnalysisMapRequest:
      value:
        scenario: paper-claim
        law: MBC
        map:
          x: {parameter: tr5_s, from: 0.005, to: 0.2, points: 100, log: true}
          y: {parameter: model_error_percent.damping, from: -20, to: 20, points: 100}
    ModalIdentification:
      summary: "flextune identify modal docs/identification/paper-table1.csv --json: eq. 4 fitted to the paper's Table 1"
      value: {"base_robot": "scara-s600", "damping": {"inertia_kg_m2": [2.3418359805614104, 0.52638125], "q2_deg": 0.0}, "estimates": [{"name": "k1_N_m_per_rad", "sigma": 34490.5477489086, "value": 131141.7308823034}, {"name": "k2_N_m_per_rad", "sigma": 7958.053638655478, "value": 13126.141583650295}, {"name": "c1_N_m_s_per_rad", "sigma": 13.860802963050737, "value": 105.40451286689427}, {"name": "c2_N_m_s_per_rad", "sigma": 1.0986137214633518, "value": 3.6241422610228287}], "kind": "modal", "notes": ["identified: k1, k2 (eq. 4 fit), c1, c2 (c = 2 zeta sqrt(k a_jj) at q2 = 0 deg)", "kept from the base robot: lengths, masses, centres of mass, inertias (they give A(q2) in eq. 4), friction, limits; measured_modes replaced by the data"], "residual_Hz": {"count": 6, "max_abs": 11.880401915199599, "mean": -1.777708073283727, "mean_abs": 6.109294728974014, "rms": 7.551687252957745, "standard_deviation": 8.039980177040217}, "robot": {"id": "scara-s600-identified", "joints": [{"com_distance_m": 0.12, "damping_N_m_s_per_rad": 105.40451286689427, "dry_friction_N_m": 2.73, "inertia_kg_m2": 0.082, "length_m": 0.324489, "mass_kg": 12.0, "max_acceleration_rad_per_s2": 6.736970912698112, "max_velocity_rad_per_s": 6.736970912698112, "stiffness_N_m_per_rad": 131141.7308823034, "viscous_friction_N_m_s_per_rad": 23.12}, {"com_distance_m": 0.225, "damping_N_m_s_per_rad": 3.6241422610228287, "dry_friction_N_m": 3.61, "inertia_kg_m2": 0.212, "length_m": 0.275019, "mass_kg": 6.21, "max_acceleration_rad_per_s2": 12.566370614359172, "max_velocity_rad_per_s": 12.566370614359172, "stiffness_N_m_per_rad": 13126.141583650295, "viscous_friction_N_m_s_per_rad": 8.915}], "measured_modes": [{"damping_ratios": [0.0951, 0.0218], "frequencies_Hz": [20.33, 81.96], "q2_deg": 0.0}, {"frequencies_Hz": [24.0, 80.0], "q2_deg": 45.0}, {"frequencies_Hz": [31.98, 75.01], "q2_deg": 90.0}], "name": "Adept Cobra S600, axes 1 and 2 (modal identification)"}, "rows": [{"fitted_Hz": [21.44435805187126, 93.84040191519959], "measured_Hz": [20.33, 81.96], "q2_deg": 0.0}, {"fitted_Hz": [22.13144561025948, 77.49081453493753], "measured_Hz": [24.0, 80.0], "q2_deg": 45.0}, {"fitted_Hz": [23.765322001420934, 63.941409446608844], "measured_Hz": [31.98, 75.01], "q2_deg": 90.0}], "warnings": []}
    Health:
      value: {status: ok, version: 0.1.0, simulations_in_progress: 0, max_concurrent_simulations: 4, live_sessions: 0, max_live_sessions: 32, live_laws_computing: 0, live_laws_waiting: 0, live_workers: 2, request_budget_s: 60,
              open_connections: 1, max_connections: 1000}
    RobotList:
      value:
        robots:
          - {id: scara-s600, name: "Adept Cobra S600, axes 1 and 2"}
    Modal:
      value:
        robot: scara-s600
        q2_deg: 30
        pose_deg: [0, 30]
        frequencies_Hz: [20.951246441167093, 82.37324035145821]
        mode_shapes:
          - [-0.18154815905185412, -0.9833820549231528]
          - [0.4639736097944843, -0.8858490217945019]
    PresetList:
      value:
        presets:
          - name: paper-table4
            builtin: true
            etag: '"8d2c1f0e5b7a3946"'
            description: "The paper's comparison (Table 4): MBC, rigid computed torque and feedforward + PD."
          - {name: my-tuning, builtin: false, etag: '"1f3e5d7c9b0a2468"', description: ""}
    PresetSaved:
      value: {name: my-tuning, builtin: false, etag: '"1f3e5d7c9b0a2468"'}
    PaperTable4Scenario:
      summary: presets/paper-table4.json, the paper's Table 4
      value:
        name: paper-table4
        description: "The paper's comparison (Table 4) on the identified Cobra S600."
        robot: scara-s600
        plant: {motor_inertia_kg_m2: [0, 0]}
        move:
          space: joint
          start: [1.5707963267948966, -1.5707963267948966]
          goal: [2.356194490192345, -1.0]
        duration_s: 2.0
        timing: {mode: continuous}
        laws:
          - {law: mbc, label: MBC, tr5_s: 0.0143, gains: {kp: [122500, 122500], kd: [700, 700]}}
          - {law: rigid, label: Rigid, tr5_s: 0.3846, gains: {kp: [169, 169], kd: [26, 26]}}
          - {law: feedforward_pd, label: Feedforward, tr5_s: 0.103, gains: {kp: [4441, 4441], kd: [184, 184]}}
        precision_band_m: 1.0e-6
    MbcResult:
      summary: One law, points=0 (metrics only)
      description: "presets/paper-table4.json with duration_s 1.0 and only its first law, through `flextune simulate --json`."
      value:
        scenario: paper-table4
        move_duration_s: 0.8204125417694254
        start_tip_m: [0.275019, 0.324489]
        goal_tip_m: [-0.17088076194174712, 0.4981587840568116]
        robot: {id: scara-s600, lengths_m: [0.324489, 0.275019], spatial: false}
        laws:
          - label: MBC
            law: mbc
            status: ok
            end_time_s: 1.0
            diverged_reason: ""
            divergence: {kind: none, summary: ""}
            gains: {kp: [122500.0, 122500.0], kd: [700.0, 700.0]}
            model_error_percent: {inertia: 0.0, stiffness: 0.0, damping: 0.0, friction: 0.0}
            metrics:
              max_abs_ex_m: 1.323878506820364e-09
              max_abs_ey_m: 3.776507440100829e-10
              mean_tip_error_m: 2.8964642751289516e-10
              std_tip_error_m: 2.443490123649699e-10
              mean_abs_joint_error_rad: [4.4976538865775995e-10, 3.2687273722463444e-10]
              std_joint_error_rad: [3.708010495562086e-10, 2.694823438141441e-10]
              time_to_precision_s: 0.0
              time_to_goal_precision_s: 0.8150000000000001
              final_tip_error_m: 2.482534153247273e-16
              peak_deflection_rad: [0.00012874637663040644, 0.0006576632995429765]
              settling_time_5pct_s: 0.673
              samples: 1001
            integrator: {method: cvode, substeps_per_tick: 0, steps: 462, rhs_evaluations: 630, jacobian_evaluations: 10, error_test_failures: 33,
                         nonlinear_convergence_failures: 1}
            wall_time_s: 0.002079097
            settings:
              law: mbc
              label: MBC
              tr5_s: 0.0143
              gains: {kp: [122500.0, 122500.0], kd: [700.0, 700.0]}
              model_coupling_com_distance_m: 0.0
              mbc_deflection_rate: automatic
    ComparisonRequest:
      value: {scenarios: [paper-table4, mbc-damping-error]}
    ComparisonTable:
      value:
        rows:
          - scenario: paper-table4
            label: MBC
            law: mbc
            status: ok
            max_abs_ex_mm: 7.343081975808019e-07
            max_abs_ey_mm: 3.784081381574822e-07
            kp: [122500.0, 122500.0]
            kd: [700.0, 700.0]
            time_to_precision_s: 0.0
            time_to_goal_precision_s: 0.8150000000000001
            final_tip_error_m: 1.1102230246251565e-16
            peak_deflection_mrad: [0.1287462647310278, 0.6576619145393092]
            settling_time_5pct_s: 0.673
    SweepRequest:
      value: {scenario: paper-table4, law: MBC, parameter: model_error_percent.damping, from: -20, to: 20, step: 10}
    MinimumTr5Request:
      value: {scenario: paper-table4, mode: minimum_tr5, law: MBC, tr5_min_s: 0.005, tr5_max_s: 0.1}
    BadJsonProblem:
      value:
        type: urn:flextune:problem:bad-request
        title: Bad Request
        status: 400
        detail: the body is not valid JSON
        instance: /api/v1/simulations
        errors:
          - {field: (body), value: "byte 11 (line 1, column 11): syntax error while parsing value - unexpected '}'", limit: must be valid JSON}
    ValidationProblem:
      value:
        type: urn:flextune:problem:validation-failed
        title: Unprocessable Entity
        status: 422
        detail: the input failed validation
        instance: /api/v1/simulations
        errors:
          - {field: duration_s, value: "100", limit: "must be in (0, 60]"}
