#include "export.h"

#include <charconv>
#include <cstdio>
#include <ostream>
#include <sstream>

namespace gyro {

const std::array<CsvColumn, kCsvColumns>& csvColumns() {
    static const std::array<CsvColumn, kCsvColumns> columns = {{
        {"t", "s", "simulated time"},
        {"x", "m", "geometric centre, inertial frame"},
        {"y", "m", "geometric centre, inertial frame"},
        {"z", "m", "geometric centre, inertial frame"},
        {"vx", "m/s", "velocity of the geometric centre"},
        {"vy", "m/s", "velocity of the geometric centre"},
        {"vz", "m/s", "velocity of the geometric centre"},
        {"w10x", "rad/s", "shell angular velocity, inertial frame"},
        {"w10y", "rad/s", "shell angular velocity, inertial frame"},
        {"w10z", "rad/s", "shell angular velocity, inertial frame"},
        {"w20x", "rad/s", "gyro case angular velocity, inertial frame"},
        {"w20y", "rad/s", "gyro case angular velocity, inertial frame"},
        {"w20z", "rad/s", "gyro case angular velocity, inertial frame"},
        {"theta_dot", "rad/s", "rotor rate relative to the case"},
        {"p0", "1", "shell attitude quaternion (scalar first)"},
        {"p1", "1", "shell attitude quaternion"},
        {"p2", "1", "shell attitude quaternion"},
        {"p3", "1", "shell attitude quaternion"},
        {"q0", "1", "case attitude relative to the shell (scalar first)"},
        {"q1", "1", "case attitude relative to the shell"},
        {"q2", "1", "case attitude relative to the shell"},
        {"q3", "1", "case attitude relative to the shell"},
        {"axis_x", "1", "gyro spin axis, unit vector, inertial frame"},
        {"axis_y", "1", "gyro spin axis, unit vector, inertial frame"},
        {"axis_z", "1", "gyro spin axis, unit vector, inertial frame"},
        {"eta", "rad", "tilt of the gyro axis from the vertical"},
        {"Hx", "kg m^2/s", "angular momentum about the contact point"},
        {"Hy", "kg m^2/s", "angular momentum about the contact point"},
        {"Hz", "kg m^2/s", "angular momentum about the contact point"},
        {"energy", "J", "mechanical energy"},
        {"normal_force", "N", "normal contact force lambda_Phi"},
        {"friction_x", "N", "tangential contact force"},
        {"friction_y", "N", "tangential contact force"},
        {"slipping", "0/1", "1 while the contact slips"},
        {"tau2_x", "N m", "motor torque on the gyro case, case frame"},
        {"tau2_y", "N m", "motor torque on the gyro case, case frame"},
        {"tau2_z", "N m", "motor torque on the gyro case, case frame"},
        {"theta", "rad", "rotor angle relative to the case"},
        {"slip_speed", "m/s", "speed |Psi| of the contact point"},
        {"ke_shell", "J", "kinetic energy of the shell (translation and rotation)"},
        {"ke_case", "J", "kinetic energy of the gyro case"},
        {"ke_rotor", "J", "kinetic energy of the rotor"},
        {"pe", "J", "potential energy of gravity (zero level: the floor); energy = ke_shell + ke_case + ke_rotor + pe"},
        {"work_motor", "J", "work done by the motor torque on the gyro case against the shell since t = 0"},
        {"dissipated_sliding", "J", "energy taken by kinetic slip friction since t = 0"},
        {"dissipated_rolling", "J", "energy taken by rolling friction since t = 0"},
        {"dissipated_spin", "J", "energy taken by spin friction since t = 0"},
        {"dissipated_internal", "J", "energy taken by the internal drive friction since t = 0"},
    }};
    return columns;
}

const std::string& csvHeader() {
    static const std::string header = [] {
        std::string h;
        for (const auto& c : csvColumns()) h += std::string(h.empty() ? "" : ",") + c.name;
        return h;
    }();
    return header;
}

CsvRow csvRow(const Sample& s) {
    CsvRow row{};
    std::size_t n = 0;
    const auto put = [&](double v) { row[n++] = v; };
    put(s.t);
    for (int i = 0; i < 3; ++i) put(s.x[idx::r0 + i]);
    for (int i = 0; i < 3; ++i) put(s.x[idx::v + i]);
    for (int i = 0; i < 3; ++i) put(s.x[idx::w1 + i]);
    for (int i = 0; i < 3; ++i) put(s.x[idx::w2 + i]);
    put(s.x[idx::thd]);
    for (int i = 0; i < 4; ++i) put(s.x[idx::p + i]);
    for (int i = 0; i < 4; ++i) put(s.x[idx::q + i]);
    for (int i = 0; i < 3; ++i) put(s.diagnostics.spinAxis[i]);
    put(s.diagnostics.tilt);
    for (int i = 0; i < 3; ++i) put(s.diagnostics.angularMomentum[i]);
    put(s.diagnostics.energy);
    put(s.contact.normalForce);
    put(s.contact.frictionForce.x());
    put(s.contact.frictionForce.y());
    put(s.slipping ? 1.0 : 0.0);
    for (int i = 0; i < 3; ++i) put(s.contact.motorTorque[i]);
    put(s.x[idx::theta]);
    put(s.slipVelocity.norm());
    const EnergyLedger& l = s.ledger;
    for (double v : {l.keShell, l.keCase, l.keRotor, l.pe, l.workMotor, l.dissipatedSliding, l.dissipatedRolling,
                     l.dissipatedSpin, l.dissipatedInternal})
        put(v);
    return row;
}

void writeCsvRow(std::ostream& out, const CsvRow& row) {
    // Each number as printf's "%.15g" in the C locale writes it (std::to_chars with a precision is
    // specified so), several times faster: a sweep's runs spent a quarter of their time here.
    char buf[1600];
    char* p = buf;
    char* const end = buf + sizeof buf - 1;
    for (std::size_t i = 0; i < row.size(); ++i) {
        if (i > 0) *p++ = ',';
        // Adding +0.0 turns -0 into 0 (the time, first, is written as it is).
        p = std::to_chars(p, end, i > 0 ? row[i] + 0.0 : row[i], std::chars_format::general, 15).ptr;
    }
    *p++ = '\n';
    out.write(buf, p - buf);
}

std::vector<std::string> csvCells(const std::string& line) {
    std::vector<std::string> out;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) out.push_back(cell);
    if (!line.empty() && line.back() == ',') out.emplace_back();
    return out;
}

}  // namespace gyro
