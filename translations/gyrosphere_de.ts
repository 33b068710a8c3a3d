<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de_DE">
<context>
    <name>About</name>
    <message>
        <location filename="../ui/widgets/aboutdialog.cpp" line="+26"/>
        <source>built into the program (not installed)</source>
        <translation>im Programm eingebaut (nicht installiert)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&lt;h3&gt;gyrosphere %1&lt;/h3&gt;&lt;p&gt;A real-time simulator of a spherical rolling robot driven by a gyro (a momentum wheel) inside its shell.&lt;/p&gt;&lt;p&gt;It implements the three-body model (shell, gyro case, rotor) of the paper &lt;i&gt;Dynamics and control of a spherical rolling robot equipped with a gyro&lt;/i&gt;: rolling contact that sticks and slips, rolling, spin and internal friction, gravity on offset mass centres, an impulse and a velocity-feedback controller. The conventions are in docs/model.md.&lt;/p&gt;&lt;p&gt;Free software under the GNU General Public License, version 3 or later. It comes with absolutely no warranty.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;gyrosphere %1&lt;/h3&gt;&lt;p&gt;Ein Echtzeit-Simulator eines kugelförmigen Rollroboters, der von einem Kreisel (einem Schwungrad) in seiner Schale angetrieben wird.&lt;/p&gt;&lt;p&gt;Er setzt das Dreikörpermodell (Schale, Kreiselgehäuse, Rotor) der Arbeit &lt;i&gt;Dynamics and control of a spherical rolling robot equipped with a gyro&lt;/i&gt; um: ein rollender Kontakt, der haftet und gleitet, Roll-, Bohr- und innere Reibung, Schwerkraft an versetzten Massenmittelpunkten, ein Impuls- und ein Geschwindigkeitsregler. Die Konventionen stehen in docs/model.md.&lt;/p&gt;&lt;p&gt;Freie Software unter der GNU General Public License, Version 3 oder später. Sie wird ohne jede Gewährleistung geliefert.&lt;/p&gt;</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Your parameter sets</source>
        <translation>Ihre Parametersätze</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Settings</source>
        <translation>Einstellungen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Presets</source>
        <translation>Voreinstellungen</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>About gyrosphere</source>
        <translation>Über gyrosphere</translation>
    </message>
</context>
<context>
    <name>Controllers</name>
    <message>
        <location filename="../core/control/controllers.cpp" line="+19"/>
        <source>none</source>
        <translation>keiner</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>impulse (controller 1)</source>
        <translation>Impuls (Regler 1)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>velocity feedback (controller 2)</source>
        <translation>Geschwindigkeitsregelung (Regler 2)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>goal seeking and path following</source>
        <translation>Zielanfahrt und Bahnfolge</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>controller 2 sent to the goal (baseline)</source>
        <translation>Regler 2 zum Ziel geschickt (Vergleich)</translation>
    </message>
</context>
<context>
    <name>Parameters</name>
    <message>
        <location filename="../core/physics/parameters.cpp" line="+29"/>
        <source>shell mass</source>
        <translation>Masse der Schale</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>gyro case mass</source>
        <translation>Masse des Kreiselgehäuses</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>rotor mass</source>
        <translation>Masse des Rotors</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>shell principal inertia, shell frame</source>
        <translation>Hauptträgheitsmomente der Schale, Schalensystem</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>gyro case principal inertia, case frame</source>
        <translation>Hauptträgheitsmomente des Kreiselgehäuses, Gehäusesystem</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>rotor principal inertia, rotor frame</source>
        <translation>Hauptträgheitsmomente des Rotors, Rotorsystem</translation>
    </message>
    <message>
        <location line="+5"/>
        <location line="+4"/>
        <source>shell radius</source>
        <translation>Radius der Schale</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>gravity</source>
        <translation>Schwerebeschleunigung</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>shell mass-centre offset, shell frame</source>
        <translation>Versatz des Massenmittelpunkts der Schale, Schalensystem</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>gyro case mass-centre offset, case frame</source>
        <translation>Versatz des Massenmittelpunkts des Kreiselgehäuses, Gehäusesystem</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>rotor mass-centre offset, case frame</source>
        <translation>Versatz des Massenmittelpunkts des Rotors, Gehäusesystem</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>static friction coefficient</source>
        <translation>Haftreibungskoeffizient</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>kinetic friction coefficient</source>
        <translation>Gleitreibungskoeffizient</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>rolling friction length</source>
        <translation>Rollreibungslänge</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>spin friction coefficient</source>
        <translation>Bohrreibungskoeffizient</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>internal drive friction</source>
        <translation>innere Reibung des Antriebs</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>rolling friction&apos;s speed at rest</source>
        <translation>Ruhegeschwindigkeit der Rollreibung</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>motor controller</source>
        <translation>Motorregler</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>motor controller, by its name in the list of controllers (allowed lists them)</source>
        <translation>Motorregler, mit seinem Namen in der Liste der Regler (zulässig nennt sie)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>velocity-error gain</source>
        <translation>Verstärkung des Geschwindigkeitsfehlers</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>controller 2&apos;s and the goal controller&apos;s gain on the shell&apos;s angular velocity error; gains act on a time scale of about 0.02/K s, and near 1000 that is too fast for the steppers (the run stops with that reason)</source>
        <translation>Verstärkung von Regler 2 und vom Zielregler auf den Fehler der Winkelgeschwindigkeit der Schale; Verstärkungen wirken auf einer Zeitskala von etwa 0,02/K s, und nahe 1000 ist das zu schnell für die Integratoren (der Lauf endet mit diesem Grund)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>nutation damping gain</source>
        <translation>Verstärkung der Nutationsdämpfung</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>initial rotor rate, relative to the case</source>
        <translation>anfängliche Rotordrehrate, relativ zum Gehäuse</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>desired shell angular velocity, floor frame</source>
        <translation>Soll-Winkelgeschwindigkeit der Schale, Bodensystem</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>desired velocity ends at</source>
        <translation>Sollgeschwindigkeit endet bei</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>kick torque, case frame</source>
        <translation>Stoß-Drehmoment, Gehäusesystem</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>kick duration</source>
        <translation>Stoßdauer</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>kick start time</source>
        <translation>Stoßbeginn</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>initial shell angular velocity, floor frame</source>
        <translation>anfängliche Winkelgeschwindigkeit der Schale, Bodensystem</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>stick/slip friction at the contact</source>
        <translation>Haft-/Gleitreibung am Kontakt</translation>
    </message>
    <message>
        <location line="+5"/>
        <location line="+4"/>
        <source>rolling friction torque</source>
        <translation>Rollreibungsmoment</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+4"/>
        <source>spin friction about the vertical</source>
        <translation>Bohrreibung um die Senkrechte</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+4"/>
        <source>internal friction in the drive</source>
        <translation>innere Reibung im Antrieb</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>goal point, floor frame</source>
        <translation>Zielpunkt, Bodensystem</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>path to follow</source>
        <translation>zu folgende Bahn</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>what the goal controller&apos;s reference does: point holds the goal; waypoints runs along the waypoints in order and stops at the last; circle goes round the goal at path_radius from its point south of it, anticlockwise; figure8 loops anticlockwise round goal + (0, path_radius), then clockwise round goal - (0, path_radius), from the goal along +x; each at path_speed from the controller&apos;s start</source>
        <translation>was die Führungsgröße des Zielreglers tut: point hält das Ziel; waypoints läuft die Wegpunkte der Reihe nach ab und hält am letzten; circle umrundet das Ziel im Abstand path_radius von seinem Punkt südlich davon, gegen den Uhrzeigersinn; figure8 umläuft goal + (0, path_radius) gegen den Uhrzeigersinn, dann goal - (0, path_radius) im Uhrzeigersinn, vom Ziel aus entlang +x; jede mit path_speed ab dem Start des Reglers</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>waypoints, floor frame</source>
        <translation>Wegpunkte, Bodensystem</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>the corners of the path of path = waypoints, inertial a^(0), in order: the reference starts at the first and stops at the last</source>
        <translation>die Ecken der Bahn bei path = waypoints, inertial a^(0), der Reihe nach: die Führungsgröße beginnt am ersten und hält am letzten</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>speed along the path</source>
        <translation>Geschwindigkeit entlang der Bahn</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>the speed of the goal controller&apos;s reference along its path; at most 0.12 m/s, so that the wanted speed&apos;s limit of 0.15 m/s leaves the position loop room to correct</source>
        <translation>die Geschwindigkeit der Führungsgröße des Zielreglers entlang ihrer Bahn; höchstens 0,12 m/s, damit die Grenze der Sollgeschwindigkeit von 0,15 m/s dem Lageregelkreis Raum zum Korrigieren lässt</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>radius of the circle or of each loop of the figure eight</source>
        <translation>Radius des Kreises oder jeder Schleife der Acht</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>the radius of path = circle, and of each of the two loops of path = figure8</source>
        <translation>der Radius bei path = circle und jeder der beiden Schleifen bei path = figure8</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>goal position gain</source>
        <translation>Lageverstärkung</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>the goal controller&apos;s wanted speed per metre of position error</source>
        <translation>die Sollgeschwindigkeit des Zielreglers je Meter Lagefehler</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>goal integral gain</source>
        <translation>Integralverstärkung</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>the goal controller&apos;s wanted speed per metre second of the position error&apos;s integral, which runs within 0.1 m of the reference and turns with its heading</source>
        <translation>die Sollgeschwindigkeit des Zielreglers je Metersekunde des Integrals des Lagefehlers, das innerhalb von 0,1 m um die Führungsgröße läuft und sich mit ihrer Richtung dreht</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>precession damping gain</source>
        <translation>Präzessionsdämpfung</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>the goal controller&apos;s damping of the gyro case&apos;s rate about the vertical (the precession); held over goal_dt, it diverges when goal_dt is too long (see goal_dt)</source>
        <translation>die Dämpfung der Drehrate des Kreiselgehäuses um die Senkrechte (der Präzession) durch den Zielregler; über goal_dt gehalten, divergiert sie, wenn goal_dt zu lang ist (siehe goal_dt)</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>the goal controller&apos;s sample period: its torque is held in between. Held, its fastest mode, of about (goal_Kz + goal_Kc + 2 K1) / (J2x + J3x) 1/s, diverges beyond 2/goal_dt, which is refused (3 ms at the default gains; Case 3&apos;s robot lifts off at 3.4 ms)</source>
        <translation>die Abtastperiode des Zielreglers: sein Drehmoment wird dazwischen gehalten. Gehalten divergiert seine schnellste Eigenform, von etwa (goal_Kz + goal_Kc + 2 K1) / (J2x + J3x) 1/s, jenseits von 2/goal_dt, was abgelehnt wird (3 ms bei den voreingestellten Verstärkungen; der Roboter von Fall 3 hebt bei 3,4 ms ab)</translation>
    </message>
    <message>
        <location line="-9"/>
        <source>goal nutation damping gain</source>
        <translation>Nutationsdämpfung des Zielreglers</translation>
    </message>
    <message>
        <location line="-44"/>
        <source>the goal of the goal and baseline controllers, inertial a^(0), a point on the floor (z must be 0); the centre of the circle and the crossing of the figure eight</source>
        <translation>das Ziel des Zielreglers und des Vergleichsreglers, inertial a^(0), ein Punkt auf dem Boden (z muss 0 sein); der Mittelpunkt des Kreises und der Kreuzungspunkt der Acht</translation>
    </message>
    <message>
        <location line="+48"/>
        <source>the goal controller&apos;s damping of the gyro case&apos;s rate across its spin axis (the nutation)</source>
        <translation>die Dämpfung der Drehrate des Kreiselgehäuses quer zu seiner Drehachse (der Nutation) durch den Zielregler</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>goal controller&apos;s sample period</source>
        <translation>Abtastperiode des Zielreglers</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>give the goal controller the true offsets</source>
        <translation>dem Zielregler die wahren Versätze geben</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>for comparison: the goal controller is told the true m2 R2 + m3 R3 and cancels its gravity torque on the gyro case (off: it knows no offset and estimates it)</source>
        <translation>zum Vergleich: der Zielregler erfährt das wahre m2 R2 + m3 R3 und hebt dessen Schweremoment auf das Kreiselgehäuse auf (aus: er kennt keinen Versatz und schätzt ihn)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>motor torque limit, per case-frame component</source>
        <translation>Motormomentgrenze je Gehäuseachse</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>each case-frame component of every controller&apos;s motor torque tau2 (the impulse&apos;s too) is clipped to [-tau_max, tau_max]; 1e6, the largest, means no limit</source>
        <translation>jede Komponente des Motordrehmoments tau2 jedes Reglers (auch des Impulses) im Gehäusesystem wird auf [-tau_max, tau_max] begrenzt; 1e6, der größte Wert, bedeutet keine Grenze</translation>
    </message>
    <message>
        <location line="-221"/>
        <source>mass of the outer shell</source>
        <translation>Masse der äußeren Schale</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>mass of the gyro case (gimbal merged in)</source>
        <translation>Masse des Kreiselgehäuses (Kardanrahmen eingerechnet)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>mass of the gyro rotor</source>
        <translation>Masse des Kreiselrotors</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>principal inertia of the shell about its mass centre, shell frame a^(1)</source>
        <translation>Hauptträgheitsmomente der Schale um ihren Massenmittelpunkt, Schalensystem a^(1)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>principal inertia of the gyro case about its mass centre, case frame a^(2)</source>
        <translation>Hauptträgheitsmomente des Kreiselgehäuses um seinen Massenmittelpunkt, Gehäusesystem a^(2)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>principal inertia of the rotor about its mass centre, rotor frame a^(3); z is the spin axis</source>
        <translation>Hauptträgheitsmomente des Rotors um seinen Massenmittelpunkt, Rotorsystem a^(3); z ist die Drehachse</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>gravity, along -a3^(0)</source>
        <translation>Schwerebeschleunigung, entlang -a3^(0)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>offset from the geometric centre to the shell&apos;s mass centre, shell frame a^(1)</source>
        <translation>Versatz vom geometrischen Mittelpunkt zum Massenmittelpunkt der Schale, Schalensystem a^(1)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>offset from the geometric centre to the gyro case&apos;s mass centre, case frame a^(2)</source>
        <translation>Versatz vom geometrischen Mittelpunkt zum Massenmittelpunkt des Kreiselgehäuses, Gehäusesystem a^(2)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>offset from the geometric centre to the rotor&apos;s mass centre, case frame a^(2)</source>
        <translation>Versatz vom geometrischen Mittelpunkt zum Massenmittelpunkt des Rotors, Gehäusesystem a^(2)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>static friction coefficient of the contact</source>
        <translation>Haftreibungskoeffizient des Kontakts</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>kinetic friction coefficient of the contact (at most mu)</source>
        <translation>Gleitreibungskoeffizient des Kontakts (höchstens mu)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>rolling friction: torque (mu_r/|r0_dot|) r0_dot x [0,0,lambda_Phi] on the shell; a large mu_r needs a larger v_eps (see v_eps)</source>
        <translation>Rollreibung: Drehmoment (mu_r/|r0_dot|) r0_dot x [0,0,lambda_Phi] auf die Schale; ein großes mu_r braucht ein größeres v_eps (siehe v_eps)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>spin friction: torque -mu_z lambda_Phi (vertical shell rate) about the vertical</source>
        <translation>Bohrreibung: Drehmoment -mu_z lambda_Phi (senkrechte Drehrate der Schale) um die Senkrechte</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>internal drive friction: torque -mu_i omega_21 on the gyro case, opposite on the shell</source>
        <translation>innere Antriebsreibung: Drehmoment -mu_i omega_21 auf das Kreiselgehäuse, entgegengesetzt auf die Schale</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>regularisation of the rolling friction at rest: |r0_dot| is taken as sqrt(|r0_dot|^2 + v_eps^2). Near rest the law damps on a time scale of about 0.017 v_eps/mu_r s; below about 1e-6 s (v_eps under about 6e-5 mu_r per s, so 6e-5 m/s at mu_r = 1) explicit steppers cannot follow it and the run stops as too stiff</source>
        <translation>Regularisierung der Rollreibung in Ruhe: |r0_dot| wird als sqrt(|r0_dot|^2 + v_eps^2) genommen. Nahe der Ruhe dämpft das Gesetz auf einer Zeitskala von etwa 0,017 v_eps/mu_r s; unter etwa 1e-6 s (v_eps unter etwa 6e-5 mu_r pro s, also 6e-5 m/s bei mu_r = 1) können explizite Integratoren ihm nicht folgen, und der Lauf endet als zu steif</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>controller 2 gain damping the nutation of the inner subsystem</source>
        <translation>Verstärkung von Regler 2, die die Nutation des inneren Teilsystems dämpft</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>initial rotor rate relative to the gyro case; the nutation period is about 25/|theta_dot0| s, so near 1e4 rad/s a tight rtol (1e-14) needs more steps than a run may take and it stops as too fast</source>
        <translation>anfängliche Drehrate des Rotors relativ zum Kreiselgehäuse; die Nutationsperiode ist etwa 25/|theta_dot0| s, daher braucht nahe 1e4 rad/s eine enge rtol (1e-14) mehr Schritte, als ein Lauf machen darf, und er endet als zu schnell</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>desired shell angular velocity of controller 2 for t &lt; t_d, inertial a^(0); [0,w,0] rolls along +x at r w</source>
        <translation>Soll-Winkelgeschwindigkeit der Schale für Regler 2 bei t &lt; t_d, inertial a^(0); [0,w,0] rollt entlang +x mit r w</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>time at which controller 2&apos;s desired velocity steps to zero</source>
        <translation>Zeitpunkt, zu dem die Sollgeschwindigkeit von Regler 2 auf null springt</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>motor torque of controller 1 while the impulse lasts, case frame a^(2); over the default 0.08 s, 100 N m still runs, 300 N m spins the bodies faster than the steppers follow and the run stops</source>
        <translation>Motordrehmoment von Regler 1, solange der Impuls dauert, Gehäusesystem a^(2); über die voreingestellten 0,08 s läuft 100 N m noch, 300 N m dreht die Körper schneller, als die Integratoren folgen, und der Lauf endet</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>duration of controller 1&apos;s impulse</source>
        <translation>Dauer des Impulses von Regler 1</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>start time of controller 1&apos;s impulse</source>
        <translation>Beginn des Impulses von Regler 1</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>initial shell angular velocity, inertial; the centre starts with the matching rolling velocity</source>
        <translation>anfängliche Winkelgeschwindigkeit der Schale, inertial; der Mittelpunkt beginnt mit der passenden Rollgeschwindigkeit</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>stick/slip friction at the contact (off: frictionless contact)</source>
        <translation>Haft-/Gleitreibung am Kontakt (aus: reibungsfreier Kontakt)</translation>
    </message>
</context>
<context>
    <name>Presets</name>
    <message>
        <location filename="../ui/widgets/translation.cpp" line="+14"/>
        <source>Case 1: impulse, ideal robot</source>
        <translation>Fall 1: Impuls, idealer Roboter</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>A 0.08 s motor impulse sets the shell rolling at a constant 0.098 m/s along -x while the gyro nutates like a dual-spin satellite; H about the contact point is conserved.</source>
        <translation>Ein Motorimpuls von 0,08 s setzt die Schale mit konstant 0,098 m/s entlang -x ins Rollen, während der Kreisel wie ein Dual-Spin-Satellit nutiert; H um den Kontaktpunkt bleibt erhalten.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Case 2: velocity feedback, ideal robot</source>
        <translation>Fall 2: Geschwindigkeitsregelung, idealer Roboter</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The feedback rolls the robot along +x and stops it a little after t = 5 s; a slow spin about the vertical remains and fades, and the gyro axis stays tilted (eta peaks near 5 s).</source>
        <translation>Die Regelung rollt den Roboter entlang +x und hält ihn kurz nach t = 5 s an; eine langsame Drehung um die Senkrechte bleibt und klingt ab, und die Kreiselachse bleibt geneigt (eta ist nahe 5 s am größten).</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Case 3: velocity feedback, offset mass centres</source>
        <translation>Fall 3: Geschwindigkeitsregelung, versetzte Massenmittelpunkte</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Gravity on the offset mass centres precesses the gyro like a spinning top: the tilt keeps growing and the shell cannot come to rest.</source>
        <translation>Die Schwerkraft an den versetzten Massenmittelpunkten lässt den Kreisel wie einen Spielkreisel präzedieren: die Neigung wächst weiter, und die Schale kommt nicht zur Ruhe.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Free play</source>
        <translation>Freies Spiel</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Velocity feedback with no set-point: steer the sphere yourself and watch the gyro axis tilt and nutate as the drive borrows its angular momentum.</source>
        <translation>Geschwindigkeitsregelung ohne Sollwert: Steuern Sie die Kugel selbst und sehen Sie, wie die Kreiselachse kippt und nutiert, während der Antrieb ihren Drehimpuls borgt.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Case 3&apos;s robot sent to a goal</source>
        <translation>Der Roboter von Fall 3 fährt ein Ziel an</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The goal controller drives Case 3&apos;s robot to (1, 0.5) m and holds it there. Gravity on the offset mass centres still tilts the gyro, but the controller damps its precession, so the tilt grows to the hanging 1.13 rad, where the mass centre is straight below the centre, and stops there; the robot is within 5 mm of the goal by 30 s and stays, at under 1 mm/s.</source>
        <translation>Der Zielregler fährt den Roboter von Fall 3 nach (1, 0,5) m und hält ihn dort. Die Schwerkraft an den versetzten Massenmittelpunkten neigt den Kreisel weiterhin, aber der Regler dämpft seine Präzession, sodass die Neigung bis zu den hängenden 1,13 rad wächst, bei denen der Massenmittelpunkt genau unter dem Mittelpunkt liegt, und dort stehen bleibt; der Roboter ist nach 30 s weniger als 5 mm vom Ziel entfernt und bleibt dort, mit unter 1 mm/s.</translation>
    </message>
</context>
<context>
    <name>QDialog</name>
    <message>
        <location filename="../ui/plots/plotexport.cpp" line="+61"/>
        <source>Picture size</source>
        <translation>Bildgröße</translation>
    </message>
    <message>
        <location line="+6"/>
        <source> px</source>
        <translation> px</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Width:</source>
        <translation>Breite:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Height:</source>
        <translation>Höhe:</translation>
    </message>
</context>
<context>
    <name>QObject</name>
    <message>
        <location filename="../ui/window/editcommand.cpp" line="+18"/>
        <source>change of %1</source>
        <translation>Änderung von %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>change of %1 parameters</source>
        <translation>Änderung von %1 Parametern</translation>
    </message>
    <message>
        <location filename="../ui/scene/qt3dscene.cpp" line="+287"/>
        <source>&lt;b&gt;No 3D view&lt;/b&gt;&lt;br&gt;&lt;br&gt;%1&lt;br&gt;&lt;br&gt;The simulation, the plots and every control work as usual.</source>
        <translation>&lt;b&gt;Keine 3D-Ansicht&lt;/b&gt;&lt;br&gt;&lt;br&gt;%1&lt;br&gt;&lt;br&gt;Die Simulation, die Diagramme und alle Bedienelemente arbeiten wie gewohnt.</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>The &apos;%1&apos; platform has no OpenGL context, which Qt3D needs.</source>
        <translation>Die Plattform &apos;%1&apos; hat keinen OpenGL-Kontext, den Qt3D braucht.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>No OpenGL context could be created on this display.</source>
        <translation>Auf dieser Anzeige konnte kein OpenGL-Kontext erzeugt werden.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The OpenGL context could not be made current.</source>
        <translation>Der OpenGL-Kontext konnte nicht aktiviert werden.</translation>
    </message>
</context>
<context>
    <name>SweepFigures</name>
    <message>
        <location filename="../core/files/sweeptable.cpp" line="+28"/>
        <source>end time (s)</source>
        <translation>Endzeit (s)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>final x (m)</source>
        <translation>End-x (m)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>final y (m)</source>
        <translation>End-y (m)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>peak tilt η (deg)</source>
        <translation>größte Neigung η (deg)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>relative drift of H, max |H - H(0)| / |H(0)|</source>
        <translation>relative Drift von H, max |H - H(0)| / |H(0)|</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>time slipping (s)</source>
        <translation>Zeit im Gleiten (s)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>time it comes to rest (s)</source>
        <translation>Zeitpunkt der Ruhe (s)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>final distance to the goal (m)</source>
        <translation>Abstand zum Ziel am Ende (m)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>time it arrives at the goal to stay (s)</source>
        <translation>Zeitpunkt, ab dem es am Ziel bleibt (s)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>largest speed at the goal (m/s)</source>
        <translation>größte Geschwindigkeit am Ziel (m/s)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>RMS distance to the path (m)</source>
        <translation>RMS-Abstand zur Bahn (m)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>largest motor torque component (N m)</source>
        <translation>größte Komponente des Motormoments (N m)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>estimated offset mass moment (kg m)</source>
        <translation>geschätztes Massenmoment der Versätze (kg m)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>offset mass moment (kg m)</source>
        <translation>Massenmoment der Versätze (kg m)</translation>
    </message>
</context>
<context>
    <name>gyro::ui</name>
    <message>
        <location filename="../ui/plots/sweepfigures.cpp" line="+42"/>
        <source> (the same in every run: %1)</source>
        <translation> (in jedem Lauf gleich: %1)</translation>
    </message>
    <message>
        <location line="+50"/>
        <source> against </source>
        <translation> gegen </translation>
    </message>
    <message>
        <location line="+21"/>
        <source> over </source>
        <translation> über </translation>
    </message>
    <message>
        <location line="+0"/>
        <source> and </source>
        <translation> und </translation>
    </message>
    <message>
        <location filename="../ui/recording/recorddialog.cpp" line="+40"/>
        <source>Record Video as PNG Pictures (for MP4 and GIF: apt-get install ffmpeg)...</source>
        <translation>Video als PNG-Bilder aufnehmen (für MP4 und GIF: apt-get install ffmpeg)...</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Record Video...</source>
        <translation>Video aufnehmen...</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Record Video</source>
        <translation>Video aufnehmen</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Frames are taken in lockstep with simulated time: every frame shows the exact state at its time, however slow the machine, and the run waits for each frame. Play / Pause (Space) pauses the recording; File &gt; Stop Recording ends it.</source>
        <translation>Die Bilder werden im Gleichschritt mit der simulierten Zeit aufgenommen: jedes Bild zeigt den genauen Zustand zu seiner Zeit, wie langsam der Rechner auch ist, und der Lauf wartet auf jedes Bild. Abspielen / Pause (Leertaste) hält die Aufnahme an; Datei &gt; Aufnahme beenden beendet sie.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>ffmpeg is not installed, so MP4 and GIF cannot be made here. Install it with
    sudo apt-get install ffmpeg
and open this dialog again; or record a folder of PNG pictures, one per frame, now.</source>
        <translation>ffmpeg ist nicht installiert, daher können hier keine MP4- und GIF-Dateien entstehen. Installieren Sie es mit
    sudo apt-get install ffmpeg
und öffnen Sie diesen Dialog erneut; oder nehmen Sie jetzt einen Ordner mit PNG-Bildern auf, eines je Bild.</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>MP4 video (H.264: browsers, presentation software)</source>
        <translation>MP4-Video (H.264: Browser, Präsentationsprogramme)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Animated GIF (slides)</source>
        <translation>Animiertes GIF (Folien)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>PNG pictures in a folder</source>
        <translation>PNG-Bilder in einem Ordner</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>the whole window</source>
        <translation>das ganze Fenster</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the 3D view alone</source>
        <translation>nur die 3D-Ansicht</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the 3D view with the plots beside it</source>
        <translation>die 3D-Ansicht mit den Diagrammen daneben</translation>
    </message>
    <message>
        <location line="+4"/>
        <source> frames/s</source>
        <translation> Bilder/s</translation>
    </message>
    <message>
        <location line="+5"/>
        <source> simulated s per video s</source>
        <translation> simulierte s je Video-s</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>until stopped</source>
        <translation>bis zum Anhalten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source> s simulated</source>
        <translation> s simuliert</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>as on the screen</source>
        <translation>wie auf dem Bildschirm</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Browse...</source>
        <translation>Durchsuchen...</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Format</source>
        <translation>Format</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+42"/>
        <source>Record</source>
        <translation>Aufnehmen</translation>
    </message>
    <message>
        <location line="-41"/>
        <source>Frame rate</source>
        <translation>Bildrate</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Speed</source>
        <translation>Tempo</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Length</source>
        <translation>Länge</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Size</source>
        <translation>Größe</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>File</source>
        <translation>Datei</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Folder for the PNG pictures</source>
        <translation>Ordner für die PNG-Bilder</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Save the video</source>
        <translation>Das Video speichern</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>MP4 videos (*.mp4)</source>
        <translation>MP4-Videos (*.mp4)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>GIF animations (*.gif)</source>
        <translation>GIF-Animationen (*.gif)</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>Size: %1.</source>
        <translation>Größe: %1.</translation>
    </message>
    <message>
        <location filename="../ui/plots/figures.cpp" line="+104"/>
        <source>Track of the centre against the goal</source>
        <translation>Spur des Mittelpunkts und das Ziel</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Track of the centre against the path</source>
        <translation>Spur des Mittelpunkts und die Bahn</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>x (m)</source>
        <translation>x (m)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>y (m)</source>
        <translation>y (m)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Distance to the goal</source>
        <translation>Abstand zum Ziel</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Distance to the path</source>
        <translation>Abstand zur Bahn</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>t (s)</source>
        <translation>t (s)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>distance (mm)</source>
        <translation>Abstand (mm)</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>centre</source>
        <translation>Mittelpunkt</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>path</source>
        <translation>Bahn</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>waypoints</source>
        <translation>Wegpunkte</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>goal</source>
        <translation>Ziel</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>goal (centre)</source>
        <translation>Ziel (Mittelpunkt)</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>distance to the goal</source>
        <translation>Abstand zum Ziel</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>distance to the path</source>
        <translation>Abstand zur Bahn</translation>
    </message>
</context>
<context>
    <name>gyro::ui::Actions</name>
    <message>
        <location filename="../ui/window/actions.cpp" line="+33"/>
        <source>Open Session...</source>
        <translation>Sitzung öffnen...</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>open a session (the run&apos;s start and every change, replayable)</source>
        <translation>eine Sitzung öffnen (der Start des Laufs und jede Änderung, wiederholbar)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Save Session...</source>
        <translation>Sitzung speichern...</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>save the session: the run so far, replayable</source>
        <translation>die Sitzung speichern: der Lauf bis jetzt, wiederholbar</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Export Data: Whole Run...</source>
        <translation>Daten exportieren: ganzer Lauf...</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>export the whole run as CSV with a JSON sidecar</source>
        <translation>den ganzen Lauf als CSV mit JSON-Begleitdatei exportieren</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Export Data: Plotted Window...</source>
        <translation>Daten exportieren: gezeigtes Zeitfenster...</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>export the plotted window as CSV with a JSON sidecar</source>
        <translation>das gezeigte Zeitfenster als CSV mit JSON-Begleitdatei exportieren</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Load Parameter Set...</source>
        <translation>Parametersatz laden...</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Save Parameter Set...</source>
        <translation>Parametersatz speichern...</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Save Window Picture...</source>
        <translation>Bild des Fensters speichern...</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Save 3D View Picture...</source>
        <translation>Bild der 3D-Ansicht speichern...</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Quit</source>
        <translation>Beenden</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Undo</source>
        <translation>Rückgängig</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>undo a parameter change</source>
        <translation>eine Parameteränderung rückgängig machen</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Redo</source>
        <translation>Wiederholen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>redo a parameter change</source>
        <translation>eine Parameteränderung wiederholen</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Play / pause</source>
        <translation>Abspielen / Pause</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>play / pause (from a scrubbed instant: on from the live end); at the run&apos;s end the run stays paused</source>
        <translation>Abspielen / Pause (von einem zurückgespulten Zeitpunkt aus: weiter vom aktuellen Ende); am Ende des Laufs bleibt der Lauf angehalten</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Continue Past the End</source>
        <translation>Über das Ende hinaus fortsetzen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the run goes on past its end (Play and Space stop there)</source>
        <translation>der Lauf geht über sein Ende hinaus weiter (Abspielen und die Leertaste halten dort)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Step one sample</source>
        <translation>Einen Abtastschritt weiter</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>one sample step (hold to repeat); while scrubbing, one kept sample on</source>
        <translation>ein Abtastschritt (halten zum Wiederholen); beim Zurückspulen ein gespeicherter Abtastwert vor</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Reset to the preset&apos;s start</source>
        <translation>Auf den Anfang der Voreinstellung zurücksetzen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>reset to the preset&apos;s start</source>
        <translation>auf den Anfang der Voreinstellung zurücksetzen</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Kick (impulse now)</source>
        <translation>Stoß (Impuls jetzt)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>kick: the impulse now</source>
        <translation>Stoß: der Impuls jetzt</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Back One Sample</source>
        <translation>Einen Abtastwert zurück</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>one kept sample back (hold to repeat): the run pauses and the view shows that instant</source>
        <translation>ein gespeicherter Abtastwert zurück (halten zum Wiederholen): der Lauf hält an und die Ansicht zeigt diesen Zeitpunkt</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Back One Second</source>
        <translation>Eine Sekunde zurück</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>one second back through the kept history</source>
        <translation>eine Sekunde zurück durch den gespeicherten Verlauf</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Forward One Second</source>
        <translation>Eine Sekunde vor</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>one second on through the kept history</source>
        <translation>eine Sekunde vor durch den gespeicherten Verlauf</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Continue from Here</source>
        <translation>Von hier aus fortsetzen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>branch the run at the scrubbed instant (the rest stays as the pinned reference); a change made while scrubbing applies there</source>
        <translation>den Lauf am zurückgespulten Zeitpunkt verzweigen (der Rest bleibt als angeheftete Referenz); eine beim Zurückspulen gemachte Änderung gilt dort</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Back to the Live End</source>
        <translation>Zurück zum laufenden Ende</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Load Script...</source>
        <translation>Skript laden...</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>drive the motor by a Python controller script (RATE and control(t, obs)); the run starts again</source>
        <translation>den Motor durch ein Python-Regler-Skript treiben (RATE und control(t, obs)); der Lauf beginnt von vorn</translation>
    </message>
    <message>
        <location line="-9"/>
        <source>Clear Goal</source>
        <translation>Ziel löschen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>clear the goal and the waypoints: back to the start&apos;s controller (undoable)</source>
        <translation>Ziel und Wegpunkte löschen: zurück zum Regler des Starts (rückgängig zu machen)</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Compare with the Paper&apos;s Controller</source>
        <translation>Mit dem Regler der Arbeit vergleichen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>with the goal controller driving to a point: the same run (its start and every change) with the paper&apos;s controller 2 inside a position loop, pinned as the reference</source>
        <translation>wenn der Zielregler zu einem Punkt fährt: derselbe Lauf (sein Start und jede Änderung) mit Regler 2 der Arbeit in einem Lageregelkreis, als Referenz angeheftet</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Reset View</source>
        <translation>Ansicht zurücksetzen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>reset the view: the default camera on the sphere; View &gt; Camera has top, side and close-up views</source>
        <translation>die Ansicht zurücksetzen: die Standardkamera auf der Kugel; Ansicht &gt; Kamera hat Ansichten von oben, von der Seite und aus der Nähe</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>New user plot (any column against any other, or its spectrum)</source>
        <translation>Neues eigenes Diagramm (jede Spalte gegen jede andere, oder ihr Spektrum)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Follow the sphere (the default view)</source>
        <translation>Der Kugel folgen (die Standardansicht)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Top: straight down</source>
        <translation>Oben: senkrecht nach unten</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Side: level with the floor</source>
        <translation>Seite: auf Höhe des Bodens</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Close-up on the gyro</source>
        <translation>Nahaufnahme des Kreisels</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Camera follows the sphere</source>
        <translation>Kamera folgt der Kugel</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Arrow: shell angular velocity</source>
        <translation>Pfeil: Winkelgeschwindigkeit der Schale</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Arrow: angular momentum H</source>
        <translation>Pfeil: Drehimpuls H</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Clear the trail</source>
        <translation>Die Spur löschen</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Pin This Run as Reference</source>
        <translation>Diesen Lauf als Referenz anheften</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>pin this run as a reference (ghost curves, violet path)</source>
        <translation>diesen Lauf als Referenz anheften (blasse Kurven, violette Bahn)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Clear the Reference</source>
        <translation>Die Referenz entfernen</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Events...</source>
        <translation>Ereignisse...</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the run&apos;s kicks, stick/slip switches, t_d, changes and branches; a click shows that instant</source>
        <translation>die Stöße des Laufs, Wechsel zwischen Haften und Gleiten, t_d, Änderungen und Verzweigungen; ein Klick zeigt diesen Zeitpunkt</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Help</source>
        <translation>Hilfe</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>this help</source>
        <translation>diese Hilfe</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>About gyrosphere</source>
        <translation>Über gyrosphere</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>arrows / WASD</source>
        <translation>Pfeile / WASD</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>manual drive (choose it under Drive)</source>
        <translation>Handsteuerung (unter Antrieb wählen)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>right click on a plot</source>
        <translation>Rechtsklick auf ein Diagramm</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>save it as PNG or SVG, or its data as CSV</source>
        <translation>als PNG oder SVG speichern, oder seine Daten als CSV</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Ctrl+click on the floor</source>
        <translation>Strg+Klick auf den Boden</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>3D view or top view: the goal (the goal controller takes over); with Shift, one waypoint more</source>
        <translation>3D-Ansicht oder Draufsicht: das Ziel (der Zielregler übernimmt); mit Umschalt ein Wegpunkt mehr</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>left drag on a waypoint</source>
        <translation>Ziehen mit links auf einem Wegpunkt</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>3D view or top view: move the waypoint</source>
        <translation>3D-Ansicht oder Draufsicht: den Wegpunkt verschieben</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>left drag</source>
        <translation>Ziehen mit links</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>3D view: orbit about the sphere (never below the floor)</source>
        <translation>3D-Ansicht: um die Kugel kreisen (nie unter den Boden)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>right or middle drag</source>
        <translation>Ziehen mit rechts oder Mitte</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>3D view: pan over the floor</source>
        <translation>3D-Ansicht: über den Boden schwenken</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>wheel</source>
        <translation>Mausrad</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>3D view: zoom, from a close-up to a few metres away</source>
        <translation>3D-Ansicht: zoomen, von einer Nahaufnahme bis einige Meter entfernt</translation>
    </message>
</context>
<context>
    <name>gyro::ui::BaselineComparison</name>
    <message>
        <location filename="../ui/window/comparison.cpp" line="+55"/>
        <source>reference: paper&apos;s controller 2 + position loop</source>
        <translation>Referenz: Regler 2 der Arbeit + Lageregelkreis</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Computing the same run with the paper&apos;s controller 2 and the position loop (%1 s)...</source>
        <translation>Derselbe Lauf wird mit Regler 2 der Arbeit und dem Lageregelkreis berechnet (%1 s)...</translation>
    </message>
    <message>
        <location line="+54"/>
        <source>The comparison was not computed: %1</source>
        <translation>Der Vergleich wurde nicht berechnet: %1</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Pinned: the paper&apos;s controller 2 to %1 s; it ends %2 mm from the goal</source>
        <translation>Angeheftet: Regler 2 der Arbeit bis %1 s; er endet %2 mm vom Ziel</translation>
    </message>
</context>
<context>
    <name>gyro::ui::EnergyPanel</name>
    <message>
        <location filename="../ui/plots/energypanel.cpp" line="+33"/>
        <source>Where the energy is, and where it went</source>
        <translation>Wo die Energie ist und wohin sie ging</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>energy (J, log scale)</source>
        <translation>Energie (J, logarithmisch)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>shell</source>
        <translation>Schale</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>case</source>
        <translation>Gehäuse</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>rotor</source>
        <translation>Rotor</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>potential</source>
        <translation>potentiell</translation>
    </message>
    <message>
        <location line="+0"/>
        <location line="+22"/>
        <location line="+19"/>
        <source>motor work</source>
        <translation>Motorarbeit</translation>
    </message>
    <message>
        <location line="-40"/>
        <location line="+41"/>
        <source>sliding</source>
        <translation>Gleiten</translation>
    </message>
    <message>
        <location line="-41"/>
        <location line="+41"/>
        <source>rolling</source>
        <translation>Rollen</translation>
    </message>
    <message>
        <location line="-41"/>
        <location line="+42"/>
        <source>spin</source>
        <translation>Bohren</translation>
    </message>
    <message>
        <location line="-42"/>
        <location line="+42"/>
        <source>internal</source>
        <translation>innen</translation>
    </message>
    <message>
        <location line="-22"/>
        <source>stored (kinetic, potential)</source>
        <translation>gespeichert (kinetisch, potentiell)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>dissipated</source>
        <translation>dissipiert</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>Energy ledger: E - E(0) = motor work - dissipated</source>
        <translation>Energiebilanz: E - E(0) = Motorarbeit - dissipiert</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>t (s)</source>
        <translation>t (s)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>energy (J)</source>
        <translation>Energie (J)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>E - E(0)</source>
        <translation>E - E(0)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>work - dissipated</source>
        <translation>Arbeit - dissipiert</translation>
    </message>
    <message>
        <location line="+94"/>
        <source>Ledger residual E - E(0) - (work - dissipated): now %1 J; largest so far %2 J (%3 of the largest entry)</source>
        <translation>Rest der Bilanz E - E(0) - (Arbeit - dissipiert): jetzt %1 J; bisher größter %2 J (%3 des größten Postens)</translation>
    </message>
</context>
<context>
    <name>gyro::ui::EventListDialog</name>
    <message>
        <location filename="../ui/timeline/eventlist.cpp" line="+25"/>
        <source>Events of the run</source>
        <translation>Ereignisse des Laufs</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>t (s)</source>
        <translation>t (s)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>kind</source>
        <translation>Art</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>detail</source>
        <translation>Einzelheit</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Click an event to show the run at that instant (the run pauses there).</source>
        <translation>Ein Klick auf ein Ereignis zeigt den Lauf in diesem Augenblick (der Lauf hält dort an).</translation>
    </message>
    <message numerus="yes">
        <location line="+41"/>
        <source>%n event(s) so far</source>
        <translation>
            <numerusform>%n Ereignis bisher</numerusform>
            <numerusform>%n Ereignisse bisher</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>gyro::ui::EventMarkers</name>
    <message>
        <location filename="../ui/timeline/eventmarkers.cpp" line="+93"/>
        <source>impulse τ₂ = %1 N m (gyro-case frame) for %2 s</source>
        <translation>Impuls τ₂ = %1 N m (System des Kreiselgehäuses) für %2 s</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>t_d: the desired shell rate steps from %1 rad/s to zero</source>
        <translation>t_d: die Soll-Drehrate der Schale springt von %1 rad/s auf null</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>the friction |λΨ| = %1 N reached its limit μ λΦ = %2 N</source>
        <translation>die Reibung |λΨ| = %1 N erreichte ihre Grenze μ λΦ = %2 N</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>the stick force |λΨ| = %1 N would exceed its limit μ λΦ = %2 N</source>
        <translation>die Haftkraft |λΨ| = %1 N läge über ihrer Grenze μ λΦ = %2 N</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>the slip velocity |Ψ| reached zero; the stick force is admissible</source>
        <translation>die Gleitgeschwindigkeit |Ψ| erreichte null; die Haftkraft ist zulässig</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>integrator: %1, rtol %2, atol %3, dt %4</source>
        <translation>Integrator: %1, rtol %2, atol %3, dt %4</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>parameters</source>
        <translation>Parameter</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>controller</source>
        <translation>Regler</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>manual drive</source>
        <translation>Handsteuerung</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>continued from the kept sample here; the run after it was dropped</source>
        <translation>hier vom gespeicherten Abtastwert aus fortgesetzt; der Lauf danach wurde verworfen</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>lift-off at t = %1 s: the normal force fell to zero (the robot would leave the floor, which the model does not cover)</source>
        <translation>Abheben bei t = %1 s: die Normalkraft fiel auf null (der Roboter würde den Boden verlassen, was das Modell nicht abdeckt)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>lift-off at t = %1 s: the normal force would be %2 N; the model needs the shell on the floor</source>
        <translation>Abheben bei t = %1 s: die Normalkraft wäre %2 N; das Modell braucht die Schale auf dem Boden</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>kick</source>
        <translation>Stoß</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>stick to slip</source>
        <translation>Haften zu Gleiten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>slip to stick</source>
        <translation>Gleiten zu Haften</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>t_d (set-point step)</source>
        <translation>t_d (Sprung des Sollwerts)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>parameter change</source>
        <translation>Parameteränderung</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>branch</source>
        <translation>Verzweigung</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>lift-off</source>
        <translation>Abheben</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>stop</source>
        <translation>Halt</translation>
    </message>
    <message>
        <location line="+74"/>
        <source>... and more</source>
        <translation>... und weitere</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>t = %1 s: %2 (%3)</source>
        <translation>t = %1 s: %2 (%3)</translation>
    </message>
</context>
<context>
    <name>gyro::ui::FrameGrabber</name>
    <message>
        <location filename="../ui/window/framegrabber.cpp" line="+109"/>
        <source>%1: %2 frames, t = %3 s</source>
        <translation>%1: %2 Bilder, t = %3 s</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1: %2 frames, %3, t = %4 s</source>
        <translation>%1: %2 Bilder, %3, t = %4 s</translation>
    </message>
    <message>
        <location line="+195"/>
        <source>the window&apos;s 3D view and plots (%1x%2) cannot hold every plot whole with the text a %3x%4 frame needs (2 % of its height): make the window larger, or choose a smaller size</source>
        <translation>die 3D-Ansicht und die Diagramme des Fensters (%1x%2) fassen nicht jedes Diagramm ganz mit der Schrift, die ein Bild von %3x%4 braucht (2 % seiner Höhe): vergrößern Sie das Fenster oder wählen Sie eine kleinere Größe</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>%1x%2 is too small for the 3D view with the plots: the smallest that holds every plot whole, with its text 2 % of the frame&apos;s height, is %3x%4 (or record the 3D view alone)</source>
        <translation>%1x%2 ist zu klein für die 3D-Ansicht mit den Diagrammen: die kleinste Größe, die jedes Diagramm ganz fasst, mit Schrift von 2 % der Bildhöhe, ist %3x%4 (oder nehmen Sie die 3D-Ansicht allein auf)</translation>
    </message>
</context>
<context>
    <name>gyro::ui::GoalTool</name>
    <message>
        <location filename="../ui/window/goaltool.cpp" line="+25"/>
        <source>%1 mm</source>
        <translation>%1 mm</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>(%1, %2) m</source>
        <translation>(%1; %2) m</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>hold the goal</source>
        <translation>das Ziel halten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>along the waypoints</source>
        <translation>entlang der Wegpunkte</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>circle round the goal</source>
        <translation>Kreis um das Ziel</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>figure eight through the goal</source>
        <translation>Acht durch das Ziel</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>(%1, %2, %3) g m</source>
        <translation>(%1; %2; %3) g m</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Goal</source>
        <translation>Ziel</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Ctrl+click on the floor (3D view or top view): the goal; Ctrl+Shift+click: a waypoint more; drag a waypoint to move it</source>
        <translation>Strg+Klick auf den Boden (3D-Ansicht oder Draufsicht): das Ziel; Strg+Umschalt+Klick: ein Wegpunkt mehr; einen Wegpunkt ziehen, um ihn zu verschieben</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Path</source>
        <translation>Pfad</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>What the goal controller&apos;s reference does: holds the goal, runs along the waypoints, or goes round a circle or a figure eight at path_speed, of radius path_radius (both under Controller); choosing one sets the goal controller driving (undoable)</source>
        <translation>Was die Führungsgröße des Zielreglers tut: sie hält das Ziel, läuft entlang der Wegpunkte oder umrundet einen Kreis oder eine Acht mit path_speed und dem Radius path_radius (beide unter Regler); eine Wahl lässt den Zielregler fahren (rückgängig zu machen)</translation>
    </message>
    <message>
        <location line="+40"/>
        <source>Waypoint %1 moved to %2</source>
        <translation>Wegpunkt %1 nach %2 verschoben</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>A path has at most %1 waypoints: this one was not added</source>
        <translation>Ein Pfad hat höchstens %1 Wegpunkte: dieser wurde nicht hinzugefügt</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Waypoint %1 at %2</source>
        <translation>Wegpunkt %1 bei %2</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Goal at %1</source>
        <translation>Ziel bei %1</translation>
    </message>
    <message>
        <location line="+3"/>
        <location line="+30"/>
        <source>; the goal controller drives now (it was %1; Undo goes back)</source>
        <translation>; jetzt fährt der Zielregler (vorher %1; Rückgängig stellt das wieder her)</translation>
    </message>
    <message>
        <location line="-22"/>
        <source>No goal to clear: the goal controller does not drive</source>
        <translation>Kein Ziel zu löschen: der Zielregler fährt nicht</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Goal cleared; the controller is %1 (Undo brings the goal back)</source>
        <translation>Ziel gelöscht; der Regler ist %1 (Rückgängig holt das Ziel zurück)</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Path: %1</source>
        <translation>Pfad: %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source> (waypoints: %1, at %2 m/s)</source>
        <translation> (Wegpunkte: %1, mit %2 m/s)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source> (radius %1 m, at %2 m/s)</source>
        <translation> (Radius %1 m, mit %2 m/s)</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>No goal: Ctrl+click on the floor to set one.</source>
        <translation>Kein Ziel: Strg+Klick auf den Boden setzt eines.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>distance to the goal: %1</source>
        <translation>Abstand zum Ziel: %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>goal %1</source>
        <translation>Ziel %1</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>cross-track error: %1</source>
        <translation>Querabweichung: %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>cross-track %1</source>
        <translation>quer %1</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>(%1, %2, %3) N m</source>
        <translation>(%1; %2; %3) N m</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>motor torque %1, limit &amp;plusmn;%2 N m%3</source>
        <translation>Motormoment %1, Grenze &amp;plusmn;%2 N m%3</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>: &lt;b style=&apos;color:#c00&apos;&gt;CLIPS&lt;/b&gt;</source>
        <translation>: &lt;b style=&apos;color:#c00&apos;&gt;BEGRENZT&lt;/b&gt;</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>motor torque %1, no limit</source>
        <translation>Motormoment %1, keine Grenze</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&lt;b style=&apos;color:#c00&apos;&gt;torque clips&lt;/b&gt;</source>
        <translation>&lt;b style=&apos;color:#c00&apos;&gt;Moment begrenzt&lt;/b&gt;</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>offset m&lt;sub&gt;2&lt;/sub&gt;R&lt;sub&gt;2&lt;/sub&gt; + m&lt;sub&gt;3&lt;/sub&gt;R&lt;sub&gt;3&lt;/sub&gt;: estimate %1, true %2</source>
        <translation>Versatz m&lt;sub&gt;2&lt;/sub&gt;R&lt;sub&gt;2&lt;/sub&gt; + m&lt;sub&gt;3&lt;/sub&gt;R&lt;sub&gt;3&lt;/sub&gt;: Schätzung %1, wahr %2</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>offset m&lt;sub&gt;2&lt;/sub&gt;R&lt;sub&gt;2&lt;/sub&gt; + m&lt;sub&gt;3&lt;/sub&gt;R&lt;sub&gt;3&lt;/sub&gt;: true %1 (this controller keeps no estimate)</source>
        <translation>Versatz m&lt;sub&gt;2&lt;/sub&gt;R&lt;sub&gt;2&lt;/sub&gt; + m&lt;sub&gt;3&lt;/sub&gt;R&lt;sub&gt;3&lt;/sub&gt;: wahr %1 (dieser Regler schätzt ihn nicht)</translation>
    </message>
</context>
<context>
    <name>gyro::ui::HelpPage</name>
    <message>
        <location filename="../ui/window/helppage.cpp" line="+19"/>
        <source>&lt;h2&gt;gyrosphere&lt;/h2&gt;&lt;p&gt;A sphere (the &lt;b&gt;shell&lt;/b&gt;) carries a &lt;b&gt;gyro case&lt;/b&gt; on a three-axis drive, and in the case a fast &lt;b&gt;rotor&lt;/b&gt;. The motors twist the case against the shell; the spinning rotor turns that into a torque on the shell, and the shell rolls.&lt;/p&gt;</source>
        <translation>&lt;h2&gt;gyrosphere&lt;/h2&gt;&lt;p&gt;Eine Kugel (die &lt;b&gt;Schale&lt;/b&gt;) trägt ein &lt;b&gt;Kreiselgehäuse&lt;/b&gt; an einem dreiachsigen Antrieb, und im Gehäuse einen schnellen &lt;b&gt;Rotor&lt;/b&gt;. Die Motoren verdrehen das Gehäuse gegen die Schale; der drehende Rotor macht daraus ein Drehmoment auf die Schale, und die Schale rollt.&lt;/p&gt;</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Keys</source>
        <translation>Tasten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The wheel over the controls scrolls them; a slider or box takes the wheel once you click it.</source>
        <translation>Das Mausrad über den Bedienelementen blättert sie; ein Schieberegler oder Feld nimmt das Rad, sobald Sie es anklicken.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&lt;h3&gt;Symbols and frames&lt;/h3&gt;&lt;ul&gt;&lt;li&gt;a&lt;sup&gt;(0)&lt;/sup&gt;: the floor&apos;s frame, z up. a&lt;sup&gt;(1)&lt;/sup&gt;, a&lt;sup&gt;(2)&lt;/sup&gt;, a&lt;sup&gt;(3)&lt;/sup&gt;: frames fixed in shell, gyro case and rotor.&lt;/li&gt;&lt;li&gt;&amp;omega;&lt;sub&gt;10&lt;/sub&gt;: the shell&apos;s angular velocity; &amp;omega;&lt;sub&gt;20&lt;/sub&gt;: the gyro case&apos;s (its wobble is the nutation); &amp;theta;&amp;#775;: the rotor&apos;s rate relative to the case.&lt;/li&gt;&lt;li&gt;&amp;eta;: tilt of the gyro axis from the vertical. H: angular momentum about the contact point.&lt;/li&gt;&lt;li&gt;&amp;lambda;&lt;sub&gt;&amp;Phi;&lt;/sub&gt;: normal force. &amp;lambda;&lt;sub&gt;&amp;Psi;&lt;/sub&gt;: friction force while the contact sticks; it slips when |&amp;lambda;&lt;sub&gt;&amp;Psi;&lt;/sub&gt;| would exceed &amp;mu; &amp;lambda;&lt;sub&gt;&amp;Phi;&lt;/sub&gt;, and then the friction is &amp;mu;&amp;prime; &amp;lambda;&lt;sub&gt;&amp;Phi;&lt;/sub&gt; against the slip.&lt;/li&gt;&lt;li&gt;R&lt;sub&gt;1&lt;/sub&gt;, R&lt;sub&gt;2&lt;/sub&gt;, R&lt;sub&gt;3&lt;/sub&gt;: offsets of the three mass centres from the sphere&apos;s centre, in the shell&apos;s frame (R&lt;sub&gt;1&lt;/sub&gt;) and the case&apos;s (R&lt;sub&gt;2&lt;/sub&gt;, R&lt;sub&gt;3&lt;/sub&gt;). The kick torque &amp;tau;&lt;sub&gt;2&lt;/sub&gt; is in the case&apos;s frame, which turns with the gyro: a kick while rolling pushes along wherever the case points then.&lt;/li&gt;&lt;li&gt;v&lt;sub&gt;&amp;epsilon;&lt;/sub&gt;: the rolling friction is regularised at rest, |v| taken as &amp;radic;(|v|&amp;sup2; + v&lt;sub&gt;&amp;epsilon;&lt;/sub&gt;&amp;sup2;).&lt;/li&gt;&lt;/ul&gt;</source>
        <translation>&lt;h3&gt;Symbole und Bezugssysteme&lt;/h3&gt;&lt;ul&gt;&lt;li&gt;a&lt;sup&gt;(0)&lt;/sup&gt;: das System des Bodens, z nach oben. a&lt;sup&gt;(1)&lt;/sup&gt;, a&lt;sup&gt;(2)&lt;/sup&gt;, a&lt;sup&gt;(3)&lt;/sup&gt;: Systeme fest in Schale, Kreiselgehäuse und Rotor.&lt;/li&gt;&lt;li&gt;&amp;omega;&lt;sub&gt;10&lt;/sub&gt;: die Winkelgeschwindigkeit der Schale; &amp;omega;&lt;sub&gt;20&lt;/sub&gt;: die des Kreiselgehäuses (sein Taumeln ist die Nutation); &amp;theta;&amp;#775;: die Drehrate des Rotors relativ zum Gehäuse.&lt;/li&gt;&lt;li&gt;&amp;eta;: Neigung der Kreiselachse gegen die Senkrechte. H: Drehimpuls um den Kontaktpunkt.&lt;/li&gt;&lt;li&gt;&amp;lambda;&lt;sub&gt;&amp;Phi;&lt;/sub&gt;: Normalkraft. &amp;lambda;&lt;sub&gt;&amp;Psi;&lt;/sub&gt;: Reibungskraft, solange der Kontakt haftet; er gleitet, wenn |&amp;lambda;&lt;sub&gt;&amp;Psi;&lt;/sub&gt;| &amp;mu; &amp;lambda;&lt;sub&gt;&amp;Phi;&lt;/sub&gt; überschreiten würde, und dann ist die Reibung &amp;mu;&amp;prime; &amp;lambda;&lt;sub&gt;&amp;Phi;&lt;/sub&gt; gegen das Gleiten.&lt;/li&gt;&lt;li&gt;R&lt;sub&gt;1&lt;/sub&gt;, R&lt;sub&gt;2&lt;/sub&gt;, R&lt;sub&gt;3&lt;/sub&gt;: Versatz der drei Massenmittelpunkte vom Mittelpunkt der Kugel, im System der Schale (R&lt;sub&gt;1&lt;/sub&gt;) und des Gehäuses (R&lt;sub&gt;2&lt;/sub&gt;, R&lt;sub&gt;3&lt;/sub&gt;). Das Stoß-Drehmoment &amp;tau;&lt;sub&gt;2&lt;/sub&gt; ist im System des Gehäuses, das sich mit dem Kreisel dreht: ein Stoß während des Rollens schiebt dorthin, wohin das Gehäuse gerade zeigt.&lt;/li&gt;&lt;li&gt;v&lt;sub&gt;&amp;epsilon;&lt;/sub&gt;: die Rollreibung ist in Ruhe regularisiert, |v| wird als &amp;radic;(|v|&amp;sup2; + v&lt;sub&gt;&amp;epsilon;&lt;/sub&gt;&amp;sup2;) genommen.&lt;/li&gt;&lt;/ul&gt;</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Presets</source>
        <translation>Voreinstellungen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&lt;h3&gt;In the 3D view&lt;/h3&gt;&lt;p&gt;The key under the view names each arrow and line. Orange arrow: the gyro axis. Teal arrow (View menu): the shell&apos;s angular velocity, drawn from the shell&apos;s surface. Near-black arrow (View menu): H, drawn from the floor beside the sphere. Coloured rings are fixed in the shell, so its rolling shows. Blue line: the path of the contact point; violet: a pinned run&apos;s path. A red ring at the contact and a reddish shell: the contact slips. The grid (a darker line every metre) goes where the sphere goes.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;In der 3D-Ansicht&lt;/h3&gt;&lt;p&gt;Die Legende unter der Ansicht benennt jeden Pfeil und jede Linie. Oranger Pfeil: die Kreiselachse. Blaugrüner Pfeil (Menü Ansicht): die Winkelgeschwindigkeit der Schale, von der Oberfläche der Schale aus gezeichnet. Fast schwarzer Pfeil (Menü Ansicht): H, vom Boden neben der Kugel aus gezeichnet. Farbige Ringe sind fest in der Schale, so dass man ihr Rollen sieht. Blaue Linie: die Bahn des Kontaktpunkts; violett: die Bahn eines angehefteten Laufs. Ein roter Ring am Kontakt und eine rötliche Schale: der Kontakt gleitet. Das Gitter (jeden Meter eine dunklere Linie) geht mit der Kugel mit.&lt;/p&gt;</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>gyrosphere help</source>
        <translation>gyrosphere-Hilfe</translation>
    </message>
</context>
<context>
    <name>gyro::ui::Instruments</name>
    <message>
        <location filename="../ui/plots/instruments.cpp" line="+23"/>
        <source>Energy</source>
        <translation>Energie</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Energy panel (where the energy is and where it went)</source>
        <translation>Energiefeld (wo die Energie ist und wohin sie ging)</translation>
    </message>
    <message>
        <location line="+27"/>
        <source>precession %1 rad/s (estimate %2)</source>
        <translation>Präzession %1 rad/s (Schätzung %2)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>the feedback couples case and shell</source>
        <translation>die Rückführung koppelt Gehäuse und Schale</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the mass centres lie off the axis</source>
        <translation>die Massenmittelpunkte liegen neben der Achse</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>precession %1 rad/s (the heavy-top estimate does not apply: %2)</source>
        <translation>Präzession %1 rad/s (die Schätzung des schweren Kreisels gilt nicht: %2)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>, </source>
        <translation>, </translation>
    </message>
    <message>
        <location line="+7"/>
        <source>User plot %1</source>
        <translation>Eigenes Diagramm %1</translation>
    </message>
</context>
<context>
    <name>gyro::ui::IntegratorPanel</name>
    <message>
        <location filename="../ui/window/integratorpanel.cpp" line="+21"/>
        <source>Integrator (advanced)</source>
        <translation>Integrator (für Fortgeschrittene)</translation>
    </message>
    <message>
        <location line="+25"/>
        <source>Stepper</source>
        <translation>Verfahren</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>rtol</source>
        <translation>rtol</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>atol</source>
        <translation>atol</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>rk4 step / first step (s)</source>
        <translation>rk4-Schritt / erster Schritt (s)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Watch the energy plot: rk4 with a coarse step drifts, dopri5 holds it.</source>
        <translation>Beobachten Sie das Energiediagramm: rk4 mit grobem Schritt driftet, dopri5 hält sie.</translation>
    </message>
    <message>
        <location line="+27"/>
        <source>%1 steps/s, %2 evaluations/s</source>
        <translation>%1 Schritte/s, %2 Auswertungen/s</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>Integrator not changed: %1</source>
        <translation>Integrator nicht geändert: %1</translation>
    </message>
</context>
<context>
    <name>gyro::ui::MainWindow</name>
    <message>
        <location filename="../ui/window/mainwindow.cpp" line="+293"/>
        <location line="+238"/>
        <source>Continue</source>
        <translation>Weiter</translation>
    </message>
    <message>
        <location line="-460"/>
        <location line="+478"/>
        <source>as fast as possible</source>
        <translation>so schnell wie möglich</translation>
    </message>
    <message>
        <location line="-470"/>
        <source>gyrosphere: a gyro-driven spherical robot</source>
        <translation>gyrosphere: ein kreiselgetriebener Kugelroboter</translation>
    </message>
    <message>
        <location line="+29"/>
        <source>The 3D view is switched off for this run.</source>
        <translation>Die 3D-Ansicht ist für diesen Lauf abgeschaltet.</translation>
    </message>
    <message>
        <location line="+38"/>
        <source>Controls</source>
        <translation>Bedienelemente</translation>
    </message>
    <message>
        <location line="+95"/>
        <source>&amp;File</source>
        <translation>&amp;Datei</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Edit</source>
        <translation>&amp;Bearbeiten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Presets</source>
        <translation>&amp;Voreinstellungen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Simulation</source>
        <translation>&amp;Simulation</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;View</source>
        <translation>&amp;Ansicht</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Camera</source>
        <translation>Kamera</translation>
    </message>
    <message>
        <location line="-4"/>
        <source>&amp;Help</source>
        <translation>&amp;Hilfe</translation>
    </message>
    <message>
        <location line="-2"/>
        <source>&amp;Controller</source>
        <translation>&amp;Regler</translation>
    </message>
    <message>
        <location line="+36"/>
        <source>Run</source>
        <translation>Lauf</translation>
    </message>
    <message>
        <location line="+11"/>
        <location line="+238"/>
        <source>Play</source>
        <translation>Abspielen</translation>
    </message>
    <message>
        <location line="-234"/>
        <source>Step</source>
        <translation>Schritt</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Reset</source>
        <translation>Zurücksetzen</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Speed</source>
        <translation>Tempo</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Preset</source>
        <translation>Voreinstellung</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Drive</source>
        <translation>Antrieb</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>manual drive (arrow keys / WASD)</source>
        <translation>Handsteuerung (Pfeiltasten / WASD)</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Manual drive: hold the arrow keys or W A S D to roll the sphere</source>
        <translation>Handsteuerung: Pfeiltasten oder W A S D halten, um die Kugel zu rollen</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Controller</source>
        <translation>Regler</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Kick: apply the impulse now (K)</source>
        <translation>Stoß: den Impuls jetzt geben (K)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Manual drive: hold the arrow keys or W A S D to roll the sphere (desired shell rate %1 rad/s)</source>
        <translation>Handsteuerung: Pfeiltasten oder W A S D halten, um die Kugel zu rollen (Soll-Drehrate der Schale %1 rad/s)</translation>
    </message>
    <message>
        <location line="+63"/>
        <source>Parameter sets skipped: %1</source>
        <translation>Übersprungene Parametersätze: %1</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Your parameter sets</source>
        <translation>Ihre Parametersätze</translation>
    </message>
    <message>
        <location line="-133"/>
        <location line="+238"/>
        <source>Pause</source>
        <translation>Pause</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Stopped: %1. The data so far is kept; press Reset to start again.</source>
        <translation>Angehalten: %1. Die bisherigen Daten bleiben erhalten; Zurücksetzen beginnt von vorn.</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>speed %1 (actual %2x)</source>
        <translation>Tempo %1 (tatsächlich %2x)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>paused (speed %1)</source>
        <translation>pausiert (Tempo %1)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1: %2 goes on</source>
        <translation>%1: %2 geht weiter</translation>
    </message>
    <message>
        <location line="+40"/>
        <source>Pinned: this run stays on the plots as pale curves and in the 3D view as a violet path</source>
        <translation>Angeheftet: dieser Lauf bleibt in den Diagrammen als blasse Kurven und in der 3D-Ansicht als violette Bahn</translation>
    </message>
    <message>
        <location filename="../ui/window/mainwindow_timeline.cpp" line="+59"/>
        <source>Nothing kept yet to go back to</source>
        <translation>Noch nichts gespeichert, zu dem man zurückgehen könnte</translation>
    </message>
    <message>
        <location line="+34"/>
        <source>The change waits: it applies at t = %1 s with Continue from Here (Ctrl+B), or at the live end with Play</source>
        <translation>Die Änderung wartet: sie wirkt bei t = %1 s mit „Von hier aus fortsetzen“ (Strg+B) oder am laufenden Ende mit Abspielen</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>The kick waits: it comes at t = %1 s with Continue from Here (Ctrl+B), or at the live end with Play</source>
        <translation>Der Stoß wartet: er kommt bei t = %1 s mit „Von hier aus fortsetzen“ (Strg+B) oder am laufenden Ende mit Abspielen</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>Continue from Here branches the run at a scrubbed instant: go back first (the time slider, or , and Shift+,)</source>
        <translation>„Von hier aus fortsetzen“ verzweigt den Lauf an einem zurückgespulten Augenblick: gehen Sie zuerst zurück (der Zeitschieber, oder , und Umschalt+,)</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Continue from Here was refused: %1</source>
        <translation>„Von hier aus fortsetzen“ wurde abgelehnt: %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>no kept sample at t = %1 s</source>
        <translation>kein gespeicherter Abtastwert bei t = %1 s</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>; a branch needs the kept state there</source>
        <translation>; eine Verzweigung braucht dort den gespeicherten Zustand</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Continued from t = %1 s: the run after it stays as the pinned reference (pale curves, violet path); a change made now applies at t = %1 s</source>
        <translation>Von t = %1 s aus fortgesetzt: der Lauf danach bleibt als angeheftete Referenz (blasse Kurven, violette Bahn); eine Änderung jetzt wirkt bei t = %1 s</translation>
    </message>
</context>
<context>
    <name>gyro::ui::ParameterPanel</name>
    <message>
        <location filename="../ui/widgets/parameterpanel.cpp" line="+98"/>
        <source>above %1, up to %2</source>
        <translation>über %1, bis %2</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>from %1 to %2</source>
        <translation>von %1 bis %2</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>a number %1</source>
        <translation>eine Zahl %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>three numbers x, y, z, each %1</source>
        <translation>drei Zahlen x, y, z, jede %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>three principal values x, y, z, each %1</source>
        <translation>drei Hauptwerte x, y, z, jeder %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>on or off</source>
        <translation>an oder aus</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>1 to %1 points (x; y) one after another, each number %2</source>
        <translation>1 bis %1 Punkte (x; y) nacheinander, jede Zahl %2</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>1 to %1 points x,y separated by &apos;;&apos;, each number %2, written with a decimal point</source>
        <translation>1 bis %1 Punkte x,y, getrennt durch „;“, jede Zahl %2, mit Dezimalpunkt geschrieben</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>in %1</source>
        <translation>in %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>allowed: %1</source>
        <translation>erlaubt: %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The slider spans %1 to %2; type any allowed value into the box.</source>
        <translation>Der Schieberegler reicht von %1 bis %2; jeden erlaubten Wert können Sie in das Feld tippen.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>applies at once, while running</source>
        <translation>wirkt sofort, auch während des Laufs</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>applies on reset</source>
        <translation>wirkt beim Zurücksetzen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>on the command line and in files: %1</source>
        <translation>auf der Befehlszeile und in Dateien: %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The rolling-friction law &amp;mu;&lt;sub&gt;r&lt;/sub&gt; v/|v| (v the centre&apos;s velocity) is singular at rest; |v| is taken as &amp;radic;(|v|&amp;sup2; + v&lt;sub&gt;&amp;epsilon;&lt;/sub&gt;&amp;sup2;).</source>
        <translation>Das Rollreibungsgesetz &amp;mu;&lt;sub&gt;r&lt;/sub&gt; v/|v| (v die Geschwindigkeit des Mittelpunkts) ist in Ruhe singulär; |v| wird als &amp;radic;(|v|&amp;sup2; + v&lt;sub&gt;&amp;epsilon;&lt;/sub&gt;&amp;sup2;) genommen.</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>never</source>
        <translation>nie</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>unlimited</source>
        <translation>unbegrenzt</translation>
    </message>
    <message>
        <location line="+78"/>
        <source>Controller</source>
        <translation>Regler</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Path of the goal controller</source>
        <translation>Pfad des Zielreglers</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Mass-centre offsets</source>
        <translation>Versatz der Massenmittelpunkte</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Friction</source>
        <translation>Reibung</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Bodies and start (advanced: applies on reset)</source>
        <translation>Körper und Start (für Fortgeschrittene: wirkt beim Zurücksetzen)</translation>
    </message>
    <message>
        <location line="+92"/>
        <source>Defaults</source>
        <translation>Standardwerte</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Back to the current preset&apos;s values for this group</source>
        <translation>Zurück zu den Werten der aktuellen Voreinstellung für diese Gruppe</translation>
    </message>
    <message>
        <location line="+68"/>
        <location line="+42"/>
        <source>%1 = %2 was not applied (%3). %1 stays %4.</source>
        <translation>%1 = %2 wurde nicht übernommen (%3). %1 bleibt %4.</translation>
    </message>
    <message>
        <location line="-37"/>
        <location line="+45"/>
        <source>%1 = %2 (was %3)</source>
        <translation>%1 = %2 (war %3)</translation>
    </message>
    <message>
        <location line="-10"/>
        <source>%1 = %2 was not applied (allowed: %3). %1 stays %4.</source>
        <translation>%1 = %2 wurde nicht übernommen (erlaubt: %3). %1 bleibt %4.</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>on</source>
        <translation>an</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>off</source>
        <translation>aus</translation>
    </message>
</context>
<context>
    <name>gyro::ui::PlotExport</name>
    <message>
        <location filename="../ui/plots/plotexport.h" line="+38"/>
        <source>Export this plot&apos;s data as CSV...</source>
        <translation>Die Daten dieses Diagramms als CSV exportieren...</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Save this plot as PNG...</source>
        <translation>Dieses Diagramm als PNG speichern...</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Save this plot as SVG...</source>
        <translation>Dieses Diagramm als SVG speichern...</translation>
    </message>
</context>
<context>
    <name>gyro::ui::PlotPanel</name>
    <message>
        <location filename="../ui/plots/plotpanel.cpp" line="+179"/>
        <source>Position of the centre</source>
        <translation>Lage des Mittelpunkts</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Gyro case rate ω₂₀ (nutation)</source>
        <translation>Drehrate ω₂₀ des Kreiselgehäuses (Nutation)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Tilt η of the gyro axis</source>
        <translation>Neigung η der Kreiselachse</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Angular momentum H about the contact</source>
        <translation>Drehimpuls H um den Kontaktpunkt</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Mechanical energy</source>
        <translation>Mechanische Energie</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>energy</source>
        <translation>Energie</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Contact forces</source>
        <translation>Kontaktkräfte</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>normal λΦ</source>
        <translation>normal λΦ</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>|friction|</source>
        <translation>|Reibung|</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>limit μλΦ</source>
        <translation>Grenze μλΦ</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>use |friction| / μλΦ (right)</source>
        <translation>Ausnutzung |Reibung| / μλΦ (rechts)</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>Freeze plots</source>
        <translation>Diagramme anhalten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stop the scrolling: drag and zoom a plot to inspect the history</source>
        <translation>Das Mitlaufen anhalten: ein Diagramm ziehen und zoomen, um den Verlauf anzusehen</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Length of the rolling time window</source>
        <translation>Länge des mitlaufenden Zeitfensters</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Window</source>
        <translation>Fenster</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>t (s)</source>
        <translation>t (s)</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>friction use</source>
        <translation>Reibungsausnutzung</translation>
    </message>
    <message>
        <location line="+16"/>
        <location line="+205"/>
        <source>pinned reference</source>
        <translation>angeheftete Referenz</translation>
    </message>
    <message>
        <location line="-187"/>
        <source>Path of the contact (top view)</source>
        <translation>Bahn des Kontaktpunkts (Draufsicht)</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Gyro-axis tip on the floor plane</source>
        <translation>Spitze der Kreiselachse in der Bodenebene</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>axis x</source>
        <translation>Achse x</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>axis y</source>
        <translation>Achse y</translation>
    </message>
    <message>
        <location line="+36"/>
        <source>path to the goal</source>
        <translation>Pfad zum Ziel</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>goal</source>
        <translation>Ziel</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>waypoints</source>
        <translation>Wegpunkte</translation>
    </message>
    <message>
        <location line="+109"/>
        <source>reference: μ = %1</source>
        <translation>Referenz: μ = %1</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>reference: %1, μ = %2</source>
        <translation>Referenz: %1, μ = %2</translation>
    </message>
</context>
<context>
    <name>gyro::ui::Presentation</name>
    <message>
        <location filename="../ui/window/presentation.cpp" line="+149"/>
        <source>Presentation</source>
        <translation>Präsentation</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Full screen for a projector: large text and lines, the chosen plots (F11, Escape leaves)</source>
        <translation>Vollbild für einen Projektor: große Schrift und Linien, die gewählten Diagramme (F11, Escape verlässt sie)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Show the Controls Panel</source>
        <translation>Die Bedienelemente zeigen</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Plots in Presentation</source>
        <translation>Diagramme in der Präsentation</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>plot %1</source>
        <translation>Diagramm %1</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Larger Text and Lines</source>
        <translation>Größere Schrift und Linien</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Smaller Text and Lines</source>
        <translation>Kleinere Schrift und Linien</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Normal Text Size</source>
        <translation>Normale Schriftgröße</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Leave Presentation</source>
        <translation>Präsentation verlassen</translation>
    </message>
</context>
<context>
    <name>gyro::ui::RecordingControl</name>
    <message>
        <location filename="../ui/window/recordingcontrol.cpp" line="+40"/>
        <source>The recording did not start.</source>
        <translation>Die Aufnahme hat nicht begonnen.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>a recording is under way: stop it first</source>
        <translation>eine Aufnahme läuft: beenden Sie sie zuerst</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>&lt;b style=&apos;color:#c00&apos;&gt;● REC&lt;/b&gt; %1</source>
        <translation>&lt;b style=&apos;color:#c00&apos;&gt;● AUFN&lt;/b&gt; %1</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Stop Recording</source>
        <translation>Aufnahme beenden</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Recorded %1</source>
        <translation>%1 aufgenommen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The video was not written: %1</source>
        <translation>Das Video wurde nicht geschrieben: %1</translation>
    </message>
</context>
<context>
    <name>gyro::ui::RunFiles</name>
    <message>
        <location filename="../ui/window/runfiles.cpp" line="+47"/>
        <source>gyrosphere sessions (*.json)</source>
        <translation>gyrosphere-Sitzungen (*.json)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>gyrosphere parameter sets (*.json)</source>
        <translation>gyrosphere-Parametersätze (*.json)</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+279"/>
        <source>PNG pictures (*.png)</source>
        <translation>PNG-Bilder (*.png)</translation>
    </message>
    <message>
        <location line="-279"/>
        <source>The picture was not saved.</source>
        <translation>Das Bild wurde nicht gespeichert.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Export the whole run</source>
        <translation>Den ganzen Lauf exportieren</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Export the plotted window</source>
        <translation>Das gezeigte Zeitfenster exportieren</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>CSV tables (*.csv)</source>
        <translation>CSV-Tabellen (*.csv)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>The data was not exported; it is still here, so try another folder.</source>
        <translation>Die Daten wurden nicht exportiert; sie sind noch da, versuchen Sie also einen anderen Ordner.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The whole run exported: %1, with its session beside it, in %2</source>
        <translation>Der ganze Lauf exportiert: %1, mit seiner Sitzung daneben, in %2</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The plotted window exported: %1, with its session beside it, in %2</source>
        <translation>Das gezeichnete Zeitfenster exportiert: %1, mit seiner Sitzung daneben, in %2</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Open a session</source>
        <translation>Eine Sitzung öffnen</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>The session was not opened.</source>
        <translation>Die Sitzung wurde nicht geöffnet.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Save the session</source>
        <translation>Die Sitzung speichern</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>The session was not saved.</source>
        <translation>Die Sitzung wurde nicht gespeichert.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Session saved: %1 in %2</source>
        <translation>Sitzung gespeichert: %1 in %2</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Load a parameter set</source>
        <translation>Einen Parametersatz laden</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>The parameter set was not loaded.</source>
        <translation>Der Parametersatz wurde nicht geladen.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Parameter set loaded: %1 from %2</source>
        <translation>Parametersatz geladen: %1 aus %2</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Save the parameter set</source>
        <translation>Den Parametersatz speichern</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The parameter set was not saved.</source>
        <translation>Der Parametersatz wurde nicht gespeichert.</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Parameter set saved: %1 in %2</source>
        <translation>Parametersatz gespeichert: %1 in %2</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Save a picture of the window</source>
        <translation>Ein Bild des Fensters speichern</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Picture of the window saved: %1 in %2</source>
        <translation>Bild des Fensters gespeichert: %1 in %2</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Picture of the 3D view saved: %1 in %2</source>
        <translation>Bild der 3D-Ansicht gespeichert: %1 in %2</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Save a picture of the 3D view</source>
        <translation>Ein Bild der 3D-Ansicht speichern</translation>
    </message>
    <message>
        <location line="+44"/>
        <source>gyrosphere</source>
        <translation>gyrosphere</translation>
    </message>
    <message>
        <location line="+29"/>
        <source>Its controller script was not run, so it was not opened.</source>
        <translation>Ihr Regler-Skript wurde nicht ausgeführt, daher wurde sie nicht geöffnet.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Opened %1: %2 changes, %3 s; press Play to run it</source>
        <translation>%1 geöffnet: %2 Änderungen, %3 s; Abspielen startet sie</translation>
    </message>
    <message>
        <location line="+64"/>
        <source>Replaying the run to export all of it...</source>
        <translation>Der Lauf wird für den Export ganz wiederholt...</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>From %1, changed in gyrosphere.</source>
        <translation>Aus %1, in gyrosphere geändert.</translation>
    </message>
    <message>
        <location line="+35"/>
        <location line="+11"/>
        <source>The last-used parameters were not restored: %1</source>
        <translation>Die zuletzt benutzten Parameter wurden nicht wiederhergestellt: %1</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Export the plot&apos;s data as CSV</source>
        <translation>Die Daten des Diagramms als CSV exportieren</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>CSV files (*.csv)</source>
        <translation>CSV-Dateien (*.csv)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The plot&apos;s data exported: %1 in %2</source>
        <translation>Die Daten des Diagramms exportiert: %1 in %2</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The plot&apos;s data was not exported.</source>
        <translation>Die Daten des Diagramms wurden nicht exportiert.</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Save the plot as SVG</source>
        <translation>Das Diagramm als SVG speichern</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Save the plot as PNG</source>
        <translation>Das Diagramm als PNG speichern</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>SVG pictures (*.svg)</source>
        <translation>SVG-Bilder (*.svg)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The plot saved: %1 in %2</source>
        <translation>Das Diagramm gespeichert: %1 in %2</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The plot was not saved.</source>
        <translation>Das Diagramm wurde nicht gespeichert.</translation>
    </message>
</context>
<context>
    <name>gyro::ui::SceneKey</name>
    <message>
        <location filename="../ui/widgets/scenekey.cpp" line="+44"/>
        <source> gyro axis</source>
        <translation> Kreiselachse</translation>
    </message>
    <message>
        <location line="+1"/>
        <source> shell&apos;s angular velocity ω&lt;sub&gt;10&lt;/sub&gt; (from its surface)</source>
        <translation> Winkelgeschwindigkeit ω&lt;sub&gt;10&lt;/sub&gt; der Schale (von ihrer Oberfläche aus)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source> angular momentum H about the contact (beside the sphere)</source>
        <translation> Drehimpuls H um den Kontaktpunkt (neben der Kugel)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source> path of the contact</source>
        <translation> Bahn des Kontaktpunkts</translation>
    </message>
    <message>
        <location line="+1"/>
        <source> pinned run&apos;s path</source>
        <translation> Bahn des angehefteten Laufs</translation>
    </message>
    <message>
        <location line="+1"/>
        <source> goal and path (Ctrl+click on the floor)</source>
        <translation> Ziel und Pfad (Strg+Klick auf den Boden)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source> the contact slips</source>
        <translation> der Kontakt gleitet</translation>
    </message>
</context>
<context>
    <name>gyro::ui::ScriptControl</name>
    <message>
        <location filename="../ui/window/scriptcontrol.cpp" line="+38"/>
        <source>The session</source>
        <translation>Die Sitzung</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The session was not opened: its controller script was not run</source>
        <translation>Die Sitzung wurde nicht geöffnet: ihr Regler-Skript wurde nicht ausgeführt</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The session was not opened: %1</source>
        <translation>Die Sitzung wurde nicht geöffnet: %1</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>The controller script was not loaded.</source>
        <translation>Das Regler-Skript wurde nicht geladen.</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>The controller script %1 drives the motor (choose a controller above to stop it)</source>
        <translation>Das Regler-Skript %1 treibt den Motor (ein Regler oben beendet es)</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>This window runs no controller scripts.</source>
        <translation>Dieses Fenster führt keine Regler-Skripte aus.</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Load a controller script</source>
        <translation>Ein Regler-Skript laden</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Python controller scripts (*.py)</source>
        <translation>Python-Regler-Skripte (*.py)</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>The controller script was not loaded; the run in the window stays as it was.</source>
        <translation>Das Regler-Skript wurde nicht geladen; der Lauf im Fenster bleibt, wie er war.</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>The controller script %1 drives the motor; the run starts again from t = 0: press Play</source>
        <translation>Das Regler-Skript %1 treibt den Motor; der Lauf beginnt wieder bei t = 0: Abspielen drücken</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Run the session&apos;s controller script?</source>
        <translation>Das Regler-Skript der Sitzung ausführen?</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 carries a controller script, %2: Python code that runs with your rights when the session plays. Run it only if you trust where it came from.</source>
        <translation>%1 enthält ein Regler-Skript, %2: Python-Code, der mit Ihren Rechten läuft, wenn die Sitzung abspielt. Führen Sie es nur aus, wenn Sie seiner Herkunft vertrauen.</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Run the Script</source>
        <translation>Skript ausführen</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>The controller script %1 could not be loaded.</source>
        <translation>Das Regler-Skript %1 ließ sich nicht laden.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The controller script %1 stopped the run at t = %2 s.</source>
        <translation>Das Regler-Skript %1 hat den Lauf bei t = %2 s angehalten.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>gyrosphere</source>
        <translation>gyrosphere</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Press Reset to run it again from the start, or load another script.</source>
        <translation>Zurücksetzen lässt es wieder von vorn laufen; oder laden Sie ein anderes Skript.</translation>
    </message>
</context>
<context>
    <name>gyro::ui::SimulationWorker</name>
    <message>
        <location filename="../ui/simulation/simulationworker.cpp" line="+57"/>
        <source>the controller script %1 could not be loaded: %2</source>
        <translation>das Regler-Skript %1 ließ sich nicht laden: %2</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the controller script %1 stopped the run at t = %2 s: %3</source>
        <translation>das Regler-Skript %1 hat den Lauf bei t = %2 s angehalten: %3</translation>
    </message>
    <message>
        <location line="+51"/>
        <source>the controller script stopped the run: Reset to run it again from the start</source>
        <translation>das Regler-Skript hat den Lauf angehalten: Zurücksetzen lässt es wieder von vorn laufen</translation>
    </message>
    <message>
        <location line="+57"/>
        <source>the session was not opened: its controller script %1 was not allowed to run</source>
        <translation>die Sitzung wurde nicht geöffnet: ihr Regler-Skript %1 durfte nicht laufen</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>the session</source>
        <translation>die Sitzung</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Continue from here was refused: the run was reset or replaced before it arrived</source>
        <translation>„Von hier aus fortsetzen“ wurde abgelehnt: der Lauf wurde vorher zurückgesetzt oder ersetzt</translation>
    </message>
    <message>
        <location line="+81"/>
        <source>a change of the opened session at t = %1 s was refused: %2</source>
        <translation>eine Änderung der geöffneten Sitzung bei t = %1 s wurde abgelehnt: %2</translation>
    </message>
    <message>
        <location line="+179"/>
        <source>end of %1 (%2 s)</source>
        <translation>Ende von %1 (%2 s)</translation>
    </message>
</context>
<context>
    <name>gyro::ui::StatusLine</name>
    <message>
        <location filename="../ui/window/statusline.cpp" line="+145"/>
        <source>t = %1 s</source>
        <translation>t = %1 s</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1, normal force %2 N</source>
        <translation>%1, Normalkraft %2 N</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&lt;b style=&apos;color:#c00&apos;&gt;SLIP&lt;/b&gt;</source>
        <translation>&lt;b style=&apos;color:#c00&apos;&gt;GLEITEN&lt;/b&gt;</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>stick</source>
        <translation>Haften</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>nutation period: theory %1 s, measured %2</source>
        <translation>Nutationsperiode: Theorie %1 s, gemessen %2</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>H change since start %1 (relative)</source>
        <translation>Änderung von H seit dem Start %1 (relativ)</translation>
    </message>
</context>
<context>
    <name>gyro::ui::TimelineBar</name>
    <message>
        <location filename="../ui/timeline/timeline.cpp" line="+21"/>
        <source>The kept history of the run: drag to see any instant again (, and . one sample, Shift+, and Shift+. one second). Right click: Continue from here (Ctrl+B)</source>
        <translation>Der gespeicherte Verlauf des Laufs: ziehen, um jeden Augenblick wieder zu sehen (, und . ein Abtastwert, Umschalt+, und Umschalt+. eine Sekunde). Rechtsklick: Von hier aus fortsetzen (Strg+B)</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Continue from Here</source>
        <translation>Von hier aus fortsetzen</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Back to the Live End</source>
        <translation>Zurück zum laufenden Ende</translation>
    </message>
    <message>
        <location line="+56"/>
        <source>Cannot show that instant: %1</source>
        <translation>Dieser Augenblick kann nicht gezeigt werden: %1</translation>
    </message>
    <message>
        <location line="+34"/>
        <source>t = %1 s (live end %2 s)</source>
        <translation>t = %1 s (laufendes Ende %2 s)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>live, t = %1 s</source>
        <translation>laufend, t = %1 s</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>; kept from %1 s (older samples have left memory)</source>
        <translation>; gespeichert ab %1 s (ältere Abtastwerte sind aus dem Speicher)</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>cursor t = %1 s: x = %2 m, y = %3 m, η = %4°, |H| = %5 kg m²/s, E = %6 J, λΦ = %7 N, %8</source>
        <translation>Cursor t = %1 s: x = %2 m, y = %3 m, η = %4°, |H| = %5 kg m²/s, E = %6 J, λΦ = %7 N, %8</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>slip</source>
        <translation>Gleiten</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>stick</source>
        <translation>Haften</translation>
    </message>
</context>
<context>
    <name>gyro::ui::UserPlot</name>
    <message>
        <location filename="../ui/plots/userplot.cpp" line="+58"/>
        <source>y against x</source>
        <translation>y gegen x</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>spectrum of y</source>
        <translation>Spektrum von y</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>x:</source>
        <translation>x:</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>y:</source>
        <translation>y:</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>User plot</source>
        <translation>Eigenes Diagramm</translation>
    </message>
    <message>
        <location line="+101"/>
        <source>%1 against %2</source>
        <translation>%1 gegen %2</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>peak %1 Hz (period %2 s)</source>
        <translation>Spitze %1 Hz (Periode %2 s)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>frequency (Hz)</source>
        <translation>Frequenz (Hz)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>amplitude</source>
        <translation>Amplitude</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>amplitude (%1)</source>
        <translation>Amplitude (%1)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Spectrum of %1 over the shown window</source>
        <translation>Spektrum von %1 über das gezeigte Zeitfenster</translation>
    </message>
</context>
<context>
    <name>gyro::ui::VideoEncoder</name>
    <message>
        <location filename="../ui/recording/videorecorder.cpp" line="+126"/>
        <source>cannot write PNG pictures into the folder &apos;%1&apos;</source>
        <translation>in den Ordner &apos;%1&apos; können keine PNG-Bilder geschrieben werden</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>ffmpeg is not installed (install it with: sudo apt-get install ffmpeg), or record PNG pictures into a folder instead</source>
        <translation>ffmpeg ist nicht installiert (installieren mit: sudo apt-get install ffmpeg), oder nehmen Sie stattdessen PNG-Bilder in einen Ordner auf</translation>
    </message>
    <message>
        <location line="+42"/>
        <location line="+4"/>
        <source>ffmpeg did not start (%1)</source>
        <translation>ffmpeg ist nicht gestartet (%1)</translation>
    </message>
    <message>
        <location line="+46"/>
        <source>; it said: %1</source>
        <translation>; es meldete: %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>ffmpeg made no progress for %1 s (it took no frame, wrote nothing and used no CPU time), so it was stopped%2</source>
        <translation>ffmpeg kam %1 s lang nicht voran (es nahm kein Bild an, schrieb nichts und verbrauchte keine Rechenzeit) und wurde beendet%2</translation>
    </message>
    <message>
        <location line="+44"/>
        <source>ffmpeg stopped taking frames: %1</source>
        <translation>ffmpeg nimmt keine Bilder mehr an: %1</translation>
    </message>
    <message>
        <location line="+27"/>
        <source>ffmpeg failed (exit code %1): %2</source>
        <translation>ffmpeg ist gescheitert (Rückgabewert %1): %2</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>ffmpeg ended before the last frame: %1</source>
        <translation>ffmpeg endete vor dem letzten Bild: %1</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>cannot write &apos;%1&apos; (%2): ffmpeg ended without error, but the file it wrote is not a whole video (%3)</source>
        <translation>&apos;%1&apos; kann nicht geschrieben werden (%2): ffmpeg endete ohne Fehler, aber die geschriebene Datei ist kein vollständiges Video (%3)</translation>
    </message>
    <message>
        <location line="+32"/>
        <source>no message</source>
        <translation>keine Meldung</translation>
    </message>
</context>
</TS>
