% The circle manoeuvre (60 s, SurgeYaw, fang2021 preset) with GNU Octave's ode45, timed.
% Called by run_peers.py as:
%   octave-cli --no-gui --quiet circle_octave.m m_u m_r X_uu N_rr L_L L_R F_L F_R t1 rtol atol reps
% Prints one line: "seconds x y psi u r steps" (median CPU time of reps runs, final state).
1;
function dy = surge_yaw(~, y, c)
  % d/dt [x y psi u r]; c = [m_u m_r X_uu N_rr L_L L_R F_L F_R]
  dy = [y(4) * cos(y(3));
        y(4) * sin(y(3));
        y(5);
        (-c(3) * y(4) * abs(y(4)) + c(7) + c(8)) / c(1);
        (-c(4) * y(5) * abs(y(5)) + c(5) * c(7) - c(6) * c(8)) / c(2)];
end
args = argv();
v = cellfun(@str2double, args);
c = v(1:8); t1 = v(9); rtol = v(10); atol = v(11); reps = v(12);
opts = odeset('RelTol', rtol, 'AbsTol', atol);
f = @(t, y) surge_yaw(t, y, c);
times = zeros(reps, 1);
for k = 1:reps
  t0 = cputime();
  [t, y] = ode45(f, [0 t1], zeros(5, 1), opts);
  times(k) = cputime() - t0;
end
printf('%.6e %.17g %.17g %.17g %.17g %.17g %d\n', median(times), y(end, :), numel(t) - 1);
