#include "qt3dscene.h"

#include "cameracontroller.h"
#include "ui/widgets/scenekey.h"
#include "scenematerials.h"

#include <Qt3DCore/QAttribute>
#include <Qt3DCore/QBoundingVolume>
#include <Qt3DCore/QBuffer>
#include <Qt3DCore/QEntity>
#include <Qt3DCore/QGeometry>
#include <Qt3DCore/QTransform>
#include <Qt3DExtras/QConeMesh>
#include <Qt3DExtras/QCuboidMesh>
#include <Qt3DExtras/QCylinderMesh>
#include <Qt3DExtras/QForwardRenderer>
#include <Qt3DExtras/QSphereMesh>
#include <Qt3DExtras/QTorusMesh>
#include <Qt3DExtras/Qt3DWindow>
#include <Qt3DLogic/QFrameAction>
#include <Qt3DRender/QCamera>
#include <Qt3DRender/QGeometryRenderer>
#include <Qt3DRender/QMaterial>
#include <Qt3DRender/QParameter>
#include <Qt3DRender/QRenderCapture>
#include <Qt3DRender/QRenderSettings>

#include <QGenericMatrix>
#include <QMouseEvent>
#include <QGuiApplication>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QQuaternion>
#include <QTimer>
#include <QVector4D>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace gyro::ui {

namespace {

const QColor kShellColour(120, 170, 230);
const QColor kFloorColour(228, 231, 236);
const QColor kGridColour(172, 178, 188);
const QColor kMajorGridColour(128, 134, 146);
const QColor kShellSlipColour(235, 120, 110);

QQuaternion toQuaternion(const Mat3& A) {
    float values[9];
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) values[3 * r + c] = static_cast<float>(A(r, c));
    return QQuaternion::fromRotationMatrix(QMatrix3x3(values));
}

bool captureIsBottomUp() {
    // Qt3DWindow puts the renderer and the RHI backend it chose into the environment. Qt3D's RHI
    // renderer hands over the rows of its read-back as the backend read them; OpenGL's
    // framebuffer has its first row at the bottom (QRhi::isYUpInFramebuffer holds for OpenGL
    // only). Qt3D's OpenGL renderer turns the rows itself.
    if (qgetenv("QT3D_RENDERER") != "rhi") return false;
    const QByteArray backend = qgetenv("QSG_RHI_BACKEND").toLower();
    return backend == "opengl" || backend == "gl" || backend == "gles2";
}

QVector3D toQt(const Vec3& v) { return {static_cast<float>(v.x()), static_cast<float>(v.y()), static_cast<float>(v.z())}; }

Qt3DCore::QEntity* part(Qt3DCore::QEntity* parent, Qt3DCore::QComponent* mesh, Qt3DCore::QComponent* material,
                        Qt3DCore::QTransform** transformOut = nullptr) {
    auto* e = new Qt3DCore::QEntity(parent);
    auto* t = new Qt3DCore::QTransform(e);
    e->addComponent(mesh);
    e->addComponent(material);
    e->addComponent(t);
    if (transformOut) *transformOut = t;
    return e;
}

// A vertex attribute of three floats per vertex, read from buffer.
void addVec3Attribute(Qt3DCore::QGeometry* geometry, const QString& name, Qt3DCore::QBuffer* buffer, uint count) {
    auto* a = new Qt3DCore::QAttribute(geometry);
    a->setName(name);
    a->setVertexBaseType(Qt3DCore::QAttribute::Float);
    a->setVertexSize(3);
    a->setAttributeType(Qt3DCore::QAttribute::VertexAttribute);
    a->setBuffer(buffer);
    a->setByteStride(3 * sizeof(float));
    a->setCount(count);
    geometry->addAttribute(a);
}

Qt3DCore::QBuffer* bufferOf(Qt3DCore::QGeometry* geometry, const std::vector<float>& floats) {
    auto* buffer = new Qt3DCore::QBuffer(geometry);
    buffer->setData(QByteArray(reinterpret_cast<const char*>(floats.data()), static_cast<int>(floats.size() * sizeof(float))));
    return buffer;
}

// An entity drawing geometry as the given primitives; returns its renderer.
Qt3DRender::QGeometryRenderer* addGeometryEntity(Qt3DCore::QEntity* entity, Qt3DCore::QGeometry* geometry,
                                                 Qt3DRender::QGeometryRenderer::PrimitiveType type) {
    auto* renderer = new Qt3DRender::QGeometryRenderer(entity);
    renderer->setGeometry(geometry);
    renderer->setPrimitiveType(type);
    entity->addComponent(renderer);
    return renderer;
}

}  // namespace

// A ribbon on the floor that grows point by point (the contact trail, a reference path): a
// triangle strip of two vertices a point, half the width either side of the path, across its
// direction there. Qt3D draws GL lines one pixel wide whatever width they ask for (Mesa, core
// profiles); a ribbon has the width it is given. The vertex buffer is allocated once at full
// capacity and only the new points are uploaded, with the last one before them, whose direction
// the next point changes; the bounding volume is fixed, so that Qt3D does not read the whole
// ribbon again each frame. When full, the older half is dropped.
class FloorRibbon {
public:
    FloorRibbon(Qt3DCore::QEntity* parent, const QColor& colour, std::size_t capacity) : m_capacity(capacity) {
        m_entity = new Qt3DCore::QEntity(parent);
        auto* geometry = new Qt3DCore::QGeometry(m_entity);
        m_buffer = new Qt3DCore::QBuffer(geometry);
        m_buffer->setData(QByteArray(static_cast<int>(2 * capacity * sizeof(QVector3D)), '\0'));
        addVec3Attribute(geometry, Qt3DCore::QAttribute::defaultPositionAttributeName(), m_buffer, 0);
        m_position = geometry->attributes().first();
        addGeometryEntity(m_entity, geometry, Qt3DRender::QGeometryRenderer::TriangleStrip);
        m_entity->addComponent(flatMaterial(m_entity, colour));
        auto* bounds = new Qt3DCore::QBoundingVolume(m_entity);
        bounds->setMinPoint(QVector3D(-1e4f, -1e4f, -1));
        bounds->setMaxPoint(QVector3D(1e4f, 1e4f, 1));
        m_entity->addComponent(bounds);
        m_entity->setEnabled(false);
    }
    // m: across the path, on the floor; every point is laid out again.
    void setWidth(float width) {
        if (width == 2 * m_halfWidth) return;
        m_halfWidth = width / 2;
        m_uploaded = 0;
        m_changed = true;
        flush();
    }
    std::size_t points() const { return m_points.size(); }
    void clear() {
        m_points.clear();
        m_uploaded = 0;
        m_changed = true;
    }
    void append(const QVector3D& p) {
        if (!m_points.empty() && (m_points.back() - p).lengthSquared() < 1e-8f) return;
        if (m_points.size() == m_capacity) {
            m_points.erase(m_points.begin(), m_points.begin() + static_cast<std::ptrdiff_t>(m_capacity / 2));
            m_uploaded = 0;
        }
        m_points.push_back(p);
        m_changed = true;
    }
    void setVisible(bool v) {
        m_visible = v;
        m_entity->setEnabled(v && m_points.size() >= 2);
    }
    // Uploads the points added since the last flush.
    void flush() {
        if (!m_changed) return;
        m_changed = false;
        const std::size_t from = m_uploaded == 0 ? 0 : m_uploaded - 1;
        if (m_points.size() > from) {
            std::vector<QVector3D> vertices;
            vertices.reserve(2 * (m_points.size() - from));
            for (std::size_t i = from; i < m_points.size(); ++i) {
                // Left of the path, then right of it: counter-clockwise seen from above, the
                // front face that the renderer does not cull.
                const QVector3D left = acrossAt(i) * m_halfWidth;
                vertices.push_back(m_points[i] + left);
                vertices.push_back(m_points[i] - left);
            }
            m_buffer->updateData(static_cast<int>(2 * from * sizeof(QVector3D)),
                                 QByteArray(reinterpret_cast<const char*>(vertices.data()),
                                            static_cast<int>(vertices.size() * sizeof(QVector3D))));
        }
        m_uploaded = m_points.size();
        m_position->setCount(static_cast<uint>(2 * m_points.size()));
        m_entity->setEnabled(m_visible && m_points.size() >= 2);
    }

private:
    // The unit vector across the path at point i to its left, on the floor: the direction from
    // the point before it to the point after it, turned a quarter (at the ends, to and from the end).
    QVector3D acrossAt(std::size_t i) const {
        const std::size_t last = m_points.size() - 1;
        QVector3D along = m_points[std::min(i + 1, last)] - m_points[i == 0 ? 0 : i - 1];
        along.setZ(0);
        if (along.lengthSquared() < 1e-12f && i > 0) along = m_points[i] - m_points[i - 1];  // the path turns back
        along.setZ(0);
        along.normalize();
        return {-along.y(), along.x(), 0};
    }

    Qt3DCore::QEntity* m_entity;
    Qt3DCore::QBuffer* m_buffer;
    Qt3DCore::QAttribute* m_position;
    std::vector<QVector3D> m_points;
    std::size_t m_capacity, m_uploaded = 0;
    float m_halfWidth = 0.002f;
    bool m_changed = false, m_visible = true;
};

// Hands the view's mouse to the goal tool before the camera sees it (installed after the camera's
// filter, it is asked first).
class FloorInput final : public QObject {
public:
    explicit FloorInput(Qt3DSceneView* view) : m_view(view) {}
    bool eventFilter(QObject*, QEvent* event) override { return m_view->takeFloorMouse(event); }

private:
    Qt3DSceneView* m_view;
};

namespace {

// m: the goal's ring, a waypoint's, on the floor.
constexpr double kGoalRing = 0.06, kWaypointRing = 0.03;
// px: a press this close to a waypoint's centre on the view drags it.
constexpr double kGrabPixels = 14;

void drawRing(FloorRibbon& ribbon, const Vec3& centre, double radius, float z);

}  // namespace

// A shaft and a cone from an origin along a vector, in the z-up world.
class Arrow {
public:
    Arrow(Qt3DCore::QEntity* parent, const QColor& color, float thickness) {
        m_entity = new Qt3DCore::QEntity(parent);
        m_transform = new Qt3DCore::QTransform(m_entity);
        m_entity->addComponent(m_transform);
        auto* material = shadedMaterial(m_entity, color);
        auto* shaft = new Qt3DExtras::QCylinderMesh(m_entity);
        shaft->setRadius(thickness);
        shaft->setLength(1.0f);
        shaft->setSlices(16);
        part(m_entity, shaft, material, &m_shaft);
        auto* head = new Qt3DExtras::QConeMesh(m_entity);
        head->setBottomRadius(thickness * 2.6f);
        head->setTopRadius(0);
        head->setLength(thickness * 7);
        head->setSlices(16);
        part(m_entity, head, material, &m_head);
        m_headLength = thickness * 7;
    }
    void set(const QVector3D& origin, const QVector3D& vector) {
        const float length = vector.length();
        if (length < 1e-6f) {
            m_entity->setEnabled(false);
            return;
        }
        m_entity->setEnabled(m_visible);
        // Meshes lie along +y: turn +y onto the vector, then scale the shaft to its length.
        m_transform->setTranslation(origin);
        m_transform->setRotation(QQuaternion::rotationTo(QVector3D(0, 1, 0), vector / length));
        const float shaft = std::max(0.0f, length - m_headLength);
        m_shaft->setScale3D(QVector3D(1, shaft, 1));
        m_shaft->setTranslation(QVector3D(0, 0.5f * shaft, 0));
        m_head->setTranslation(QVector3D(0, shaft + 0.5f * m_headLength, 0));
    }
    void setVisible(bool v) {
        m_visible = v;
        if (!v) m_entity->setEnabled(false);
    }

private:
    Qt3DCore::QEntity* m_entity;
    Qt3DCore::QTransform* m_transform;
    Qt3DCore::QTransform* m_shaft = nullptr;
    Qt3DCore::QTransform* m_head = nullptr;
    float m_headLength;
    bool m_visible = true;
};

FallbackSceneView::FallbackSceneView(const QString& reason) {
    m_label = new QLabel;
    m_label->setAlignment(Qt::AlignCenter);
    m_label->setWordWrap(true);
    m_label->setMinimumSize(320, 240);
    m_label->setStyleSheet("QLabel { background: #20242a; color: #e8e8e8; font-size: 15px; padding: 24px; }");
    m_label->setText(QObject::tr("<b>No 3D view</b><br><br>%1<br><br>The simulation, the plots and every "
                                 "control work as usual.")
                         .arg(reason.toHtmlEscaped()));
}

QString openGlUnavailableReason() {
    const QString platform = QGuiApplication::platformName();
    if (platform == "offscreen" || platform == "minimal")
        return QObject::tr("The '%1' platform has no OpenGL context, which Qt3D needs.").arg(platform);
    QOpenGLContext context;
    if (!context.create()) return QObject::tr("No OpenGL context could be created on this display.");
    QOffscreenSurface surface;
    surface.create();
    if (!context.makeCurrent(&surface)) return QObject::tr("The OpenGL context could not be made current.");
    context.doneCurrent();
    return {};
}

std::unique_ptr<SceneView> makeSceneView() {
    const QString reason = openGlUnavailableReason();
    if (!reason.isEmpty()) return std::make_unique<FallbackSceneView>(reason);
    return std::make_unique<Qt3DSceneView>();
}

Qt3DSceneView::Qt3DSceneView() {
    m_window = new Qt3DExtras::Qt3DWindow;
    m_window->defaultFrameGraph()->setClearColor(kFloorColour);
    // The capture node becomes the frame graph's root, the forward renderer its child.
    m_capture = new Qt3DRender::QRenderCapture;
    m_window->activeFrameGraph()->setParent(m_capture);
    m_window->setActiveFrameGraph(m_capture);
    // Software GL is fill-rate bound on two cores: draw when the scene changes (a new snapshot,
    // a camera move), not continuously, so that the simulation and the window keep their share.
    m_window->renderSettings()->setRenderPolicy(Qt3DRender::QRenderSettings::OnDemand);
    m_container = QWidget::createWindowContainer(m_window);
    m_container->setMinimumSize(320, 240);
    m_container->setFocusPolicy(Qt::NoFocus);
    m_root = new Qt3DCore::QEntity;
    auto* frames = new Qt3DLogic::QFrameAction(m_root);
    QObject::connect(frames, &Qt3DLogic::QFrameAction::triggered, [this](float) { ++m_frames; });
    m_root->addComponent(frames);
    m_world = new Qt3DCore::QEntity(m_root);
    auto* worldTransform = new Qt3DCore::QTransform(m_world);
    worldTransform->setRotation(QQuaternion::fromAxisAndAngle(1, 0, 0, -90));  // z-up into y-up
    m_world->addComponent(worldTransform);

    Qt3DRender::QCamera* camera = m_window->camera();
    camera->lens()->setPerspectiveProjection(40.0f, 16.0f / 10.0f, 0.02f, 100.0f);
    buildScene(0.15);
    // Our own controller: Qt3D's orbit controller pans on the left button and lets the camera
    // wander under the floor or out of reach.
    m_camera = std::make_unique<CameraController>(camera, m_radius);
    m_window->installEventFilter(m_camera.get());
    m_floorInput = std::make_unique<FloorInput>(this);
    m_window->installEventFilter(m_floorInput.get());
    m_window->setRootEntity(m_root);
    layOutPaths();
    QObject::connect(m_window, &QWindow::heightChanged, m_container, [this] { layOutPaths(); });
    m_captureBottomUp = captureIsBottomUp();
}

Qt3DSceneView::~Qt3DSceneView() {
    // A container placed in a layout belongs to its parent; a free-standing one is ours, and
    // left alive its Qt3D window would go on drawing.
    if (m_container != nullptr && m_container->parent() == nullptr) delete m_container;
}

void Qt3DSceneView::buildScene(double radius) {
    m_radius = radius;
    const float r = static_cast<float>(radius);
    // The order is the drawing order (the forward renderer draws in the order of the tree).
    buildFloor();
    m_trail = std::make_unique<FloorRibbon>(m_world, sceneColours().trail, kPathCapacity);
    m_reference = std::make_unique<FloorRibbon>(m_world, sceneColours().reference, kPathCapacity);
    m_goalPath = std::make_unique<FloorRibbon>(m_world, sceneColours().goal, 1024);
    m_goalMark = std::make_unique<FloorRibbon>(m_world, sceneColours().goal, 64);
    Qt3DExtras::QSphereMesh* sphere = buildShell(r);
    buildRotor(r);
    buildArrowsAndSlipCue(r);
    buildTranslucentParts(r, sphere);
}

// Floor: the background colour itself (a floor quad would cost a full-screen pass of
// fragments on software GL) under a grid of 0.25 m with a darker line every metre, fading
// into the background towards its edge at 4 m so that it reads as a floor, not a box. The
// grid moves with the sphere in whole metres, so its lines stay where they are on the floor.
void Qt3DSceneView::buildFloor() {
    const float half = 4.0f, step = 0.25f;
    const int lines = static_cast<int>(std::lround(2 * half / step));
    std::vector<float> positions, colours;
    auto colourAt = [&](float x, float y, bool major) {
        const float d = std::sqrt(x * x + y * y);
        const float fade = std::clamp((d - 1.5f) / (half - 1.5f), 0.0f, 1.0f);
        const QColor& line = major ? kMajorGridColour : kGridColour;
        for (auto [l, b] : {std::pair{line.redF(), kFloorColour.redF()}, std::pair{line.greenF(), kFloorColour.greenF()},
                            std::pair{line.blueF(), kFloorColour.blueF()}})
            colours.push_back(static_cast<float>(l + (b - l) * fade));
    };
    auto segment = [&](float x0, float y0, float x1, float y1, bool major) {
        positions.insert(positions.end(), {x0, y0, 0.0005f, x1, y1, 0.0005f});
        colourAt(x0, y0, major);
        colourAt(x1, y1, major);
    };
    for (int i = 0; i <= lines; ++i) {
        const float a = -half + step * static_cast<float>(i);
        const bool major = i % 4 == 0;
        for (int j = 0; j < lines; ++j) {
            const float b0 = -half + step * static_cast<float>(j), b1 = b0 + step;
            segment(a, b0, a, b1, major);
            segment(b0, a, b1, a, major);
        }
    }
    auto* entity = new Qt3DCore::QEntity(m_world);
    m_floor = new Qt3DCore::QTransform(entity);
    entity->addComponent(m_floor);
    auto* geometry = new Qt3DCore::QGeometry(entity);
    const auto count = static_cast<uint>(positions.size() / 3);
    addVec3Attribute(geometry, Qt3DCore::QAttribute::defaultPositionAttributeName(), bufferOf(geometry, positions), count);
    addVec3Attribute(geometry, Qt3DCore::QAttribute::defaultColorAttributeName(), bufferOf(geometry, colours), count);
    addGeometryEntity(entity, geometry, Qt3DRender::QGeometryRenderer::Lines);
    entity->addComponent(vertexColourMaterial(entity));
}

// The shell: translucent sphere with three great circles fixed in it, so rolling shows. Returns
// the sphere's mesh, drawn last of all (buildTranslucentParts).
Qt3DExtras::QSphereMesh* Qt3DSceneView::buildShell(float r) {
    auto* shellEntity = new Qt3DCore::QEntity(m_world);
    m_shell = new Qt3DCore::QTransform(shellEntity);
    shellEntity->addComponent(m_shell);
    auto* sphere = new Qt3DExtras::QSphereMesh(shellEntity);
    sphere->setRadius(r);
    sphere->setRings(32);
    sphere->setSlices(48);
    const QColor ringColors[] = {QColor(200, 40, 40), QColor(30, 140, 60), QColor(40, 60, 200)};
    const QQuaternion ringTurns[] = {QQuaternion::fromAxisAndAngle(0, 1, 0, 90),
                                     QQuaternion::fromAxisAndAngle(1, 0, 0, 90), QQuaternion()};
    for (int i = 0; i < 3; ++i) {
        auto* ring = new Qt3DExtras::QTorusMesh(shellEntity);
        ring->setRadius(r);
        ring->setMinorRadius(r * 0.025f);
        ring->setRings(72);
        ring->setSlices(6);
        Qt3DCore::QTransform* at = nullptr;
        part(shellEntity, ring, shadedMaterial(shellEntity, ringColors[i]), &at);
        at->setRotation(ringTurns[i]);
    }
    // A marker dot on the shell, for the eye to follow.
    auto* dot = new Qt3DExtras::QSphereMesh(shellEntity);
    dot->setRadius(r * 0.09f);
    Qt3DCore::QTransform* dotAt = nullptr;
    part(shellEntity, dot, shadedMaterial(shellEntity, QColor(250, 200, 0)), &dotAt);
    dotAt->setTranslation(QVector3D(0.7071f * r, 0, 0.7071f * r));
    return sphere;
}

// Gyro case: a squat box; rotor: a disk with a rim marker; both centred in the shell.
void Qt3DSceneView::buildRotor(float r) {
    auto* rotorEntity = new Qt3DCore::QEntity(m_world);
    m_rotor = new Qt3DCore::QTransform(rotorEntity);
    rotorEntity->addComponent(m_rotor);
    auto* disk = new Qt3DExtras::QCylinderMesh(rotorEntity);
    disk->setRadius(r * 0.36f);
    disk->setLength(r * 0.12f);
    disk->setSlices(40);
    Qt3DCore::QTransform* diskAt = nullptr;
    part(rotorEntity, disk, shadedMaterial(rotorEntity, QColor(190, 150, 60)), &diskAt);
    diskAt->setRotation(QQuaternion::fromAxisAndAngle(1, 0, 0, 90));  // cylinder's y onto the spin axis z
    auto* marker = new Qt3DExtras::QCuboidMesh(rotorEntity);
    marker->setXExtent(r * 0.1f);
    marker->setYExtent(r * 0.1f);
    marker->setZExtent(r * 0.14f);
    Qt3DCore::QTransform* markerAt = nullptr;
    part(rotorEntity, marker, shadedMaterial(rotorEntity, QColor(40, 40, 40)), &markerAt);
    markerAt->setTranslation(QVector3D(r * 0.3f, 0, 0));
}

// The gyro axis, the shell's rate and the angular momentum as arrows; the slip cue.
void Qt3DSceneView::buildArrowsAndSlipCue(float r) {
    m_axisArrow = std::make_unique<Arrow>(m_world, sceneColours().gyroAxis, r * 0.03f);
    m_rateArrow = std::make_unique<Arrow>(m_world, sceneColours().shellRate, r * 0.03f);
    m_momentumArrow = std::make_unique<Arrow>(m_world, sceneColours().momentum, r * 0.025f);
    m_rateArrow->setVisible(m_options.showShellRate);
    m_momentumArrow->setVisible(m_options.showMomentum);

    // Slip cue: a red ring around the contact point while the contact slips.
    m_slipCueEntity = new Qt3DCore::QEntity(m_world);
    m_slipCue = new Qt3DCore::QTransform(m_slipCueEntity);
    auto* cue = new Qt3DExtras::QTorusMesh(m_slipCueEntity);
    cue->setRadius(r * 0.45f);
    cue->setMinorRadius(r * 0.05f);
    cue->setRings(48);
    cue->setSlices(8);
    m_slipCueEntity->addComponent(cue);
    m_slipCueEntity->addComponent(shadedMaterial(m_slipCueEntity, sceneColours().slip));
    m_slipCueEntity->addComponent(m_slipCue);
    m_slipCueEntity->setEnabled(false);
}

// The translucent parts last, the outermost last of all (the forward renderer draws in the order
// of the tree): they blend over what is already drawn and leave the depth alone.
void Qt3DSceneView::buildTranslucentParts(float r, Qt3DExtras::QSphereMesh* sphere) {
    auto* caseEntity = new Qt3DCore::QEntity(m_world);
    m_case = new Qt3DCore::QTransform(caseEntity);
    caseEntity->addComponent(m_case);
    auto* box = new Qt3DExtras::QCuboidMesh(caseEntity);
    box->setXExtent(r * 0.95f);
    box->setYExtent(r * 0.95f);
    box->setZExtent(r * 0.45f);
    part(caseEntity, box, shadedMaterial(caseEntity, QColor(90, 90, 100), 0.45f));
    auto* glass = new Qt3DCore::QEntity(m_world);
    m_glass = new Qt3DCore::QTransform(glass);
    glass->addComponent(m_glass);
    glass->addComponent(sphere);
    glass->addComponent(shadedMaterial(glass, kShellColour, 0.22f, &m_shellColour));
}

void Qt3DSceneView::setContinuousRendering(bool on) {
    m_continuous = on;
    m_window->renderSettings()->setRenderPolicy(on ? Qt3DRender::QRenderSettings::Always
                                                   : Qt3DRender::QRenderSettings::OnDemand);
}

void Qt3DSceneView::drawForAMoment() {
    if (m_continuous) return;
    if (!m_backToOnDemand) {
        m_backToOnDemand = new QTimer(m_container);
        m_backToOnDemand->setSingleShot(true);
        m_backToOnDemand->setInterval(300);  // a few frames on software GL
        QObject::connect(m_backToOnDemand, &QTimer::timeout, m_container, [this] {
            if (!m_continuous) m_window->renderSettings()->setRenderPolicy(Qt3DRender::QRenderSettings::OnDemand);
        });
    }
    m_window->renderSettings()->setRenderPolicy(Qt3DRender::QRenderSettings::Always);
    m_backToOnDemand->start();
}

void Qt3DSceneView::setOptions(const SceneOptions& o) {
    const bool followAgain = o.follow && !m_options.follow;
    m_options = o;
    if (followAgain) m_camera->recentre();  // back on the sphere, at the same angles and distance
    m_rateArrow->setVisible(o.showShellRate);
    m_momentumArrow->setVisible(o.showMomentum);
}

void Qt3DSceneView::setReferencePath(const std::vector<std::pair<double, double>>& path) {
    m_reference->clear();
    const std::size_t stride = std::max<std::size_t>(1, path.size() / (kPathCapacity - 1));
    for (std::size_t i = 0; i < path.size(); i += stride)
        m_reference->append(QVector3D(static_cast<float>(path[i].first), static_cast<float>(path[i].second), 0.0015f));
    if (!path.empty())
        m_reference->append(QVector3D(static_cast<float>(path.back().first), static_cast<float>(path.back().second), 0.0015f));
    m_reference->flush();
    drawForAMoment();
}

void Qt3DSceneView::setLineScale(double scale) {
    m_lineScale = scale;
    layOutPaths();
}

std::size_t Qt3DSceneView::trailPoints() const { return m_trail->points(); }

double Qt3DSceneView::pathWidth() const {
    return kPathPixels * m_lineScale * m_camera->floorMetresPerPixelAtHome(m_window->height());
}

void Qt3DSceneView::layOutPaths() {
    const auto width = static_cast<float>(pathWidth());
    m_trail->setWidth(width);
    m_reference->setWidth(width);
    // The goal's path under the trail and wider than it; the rings over both.
    m_goalPath->setWidth(1.5f * width);
    m_goalMark->setWidth(2.0f * width);
    for (auto& mark : m_waypointMarks) mark->setWidth(1.5f * width);
}

namespace {

void drawRing(FloorRibbon& ribbon, const Vec3& centre, double radius, float z) {
    ribbon.clear();
    constexpr int chords = 40;
    for (int i = 0; i <= chords + 1; ++i) {  // one chord past the start: the ring closes without a notch
        const double a = 2 * M_PI * i / chords;
        ribbon.append(QVector3D(static_cast<float>(centre.x() + radius * std::cos(a)),
                                static_cast<float>(centre.y() + radius * std::sin(a)), z));
    }
    ribbon.flush();
}

}  // namespace

void Qt3DSceneView::setGoalDrawing(const GoalDrawing& d) {
    if (d == m_goalDrawing) return;
    m_goalDrawing = d;
    m_goalPath->clear();
    if (d.shown)
        for (const Vec3& p : d.path) m_goalPath->append(QVector3D(static_cast<float>(p.x()), static_cast<float>(p.y()), 0.0012f));
    m_goalPath->flush();
    if (d.shown && d.goalMarked) drawRing(*m_goalMark, d.goal, kGoalRing, 0.003f);
    else {
        m_goalMark->clear();
        m_goalMark->flush();
    }
    const std::size_t marks = d.shown ? d.waypoints.size() : 0;
    while (m_waypointMarks.size() < marks) {
        m_waypointMarks.push_back(std::make_unique<FloorRibbon>(m_world, sceneColours().goal, 48));
        m_waypointMarks.back()->setWidth(static_cast<float>(1.5 * pathWidth()));
    }
    for (std::size_t i = 0; i < m_waypointMarks.size(); ++i) {
        if (i < marks) drawRing(*m_waypointMarks[i], d.waypoints[i], kWaypointRing, 0.003f);
        else {
            m_waypointMarks[i]->clear();
            m_waypointMarks[i]->flush();
        }
    }
    drawForAMoment();
}

std::optional<Vec3> Qt3DSceneView::floorPointAt(const QPointF& pixel) const {
    const Qt3DRender::QCamera* camera = m_window->camera();
    const QRect viewport(0, 0, m_window->width(), m_window->height());
    // Window coordinates count from the bottom row up.
    const auto unproject = [&](float depth) {
        return QVector3D(static_cast<float>(pixel.x()), static_cast<float>(viewport.height() - pixel.y()), depth)
            .unproject(camera->viewMatrix(), camera->projectionMatrix(), viewport);
    };
    const QVector3D nearPoint = unproject(0), farPoint = unproject(1);
    const QVector3D along = farPoint - nearPoint;
    if (std::abs(along.y()) < 1e-9f) return std::nullopt;
    const float f = -nearPoint.y() / along.y();  // the Qt3D world's floor is y = 0
    if (f <= 0) return std::nullopt;
    const QVector3D hit = nearPoint + f * along;
    return Vec3(hit.x(), -hit.z(), 0);  // y-up back into z-up
}

QPointF Qt3DSceneView::pixelOf(const Vec3& floorPoint) const {
    const Qt3DRender::QCamera* camera = m_window->camera();
    const QRect viewport(0, 0, m_window->width(), m_window->height());
    const QVector3D w = QVector3D(static_cast<float>(floorPoint.x()), 0, static_cast<float>(-floorPoint.y()))
                            .project(camera->viewMatrix(), camera->projectionMatrix(), viewport);
    return {w.x(), viewport.height() - w.y()};
}

bool Qt3DSceneView::takeFloorMouse(QEvent* event) {
    const auto type = event->type();
    if (!m_floorHandler ||
        (type != QEvent::MouseButtonPress && type != QEvent::MouseMove && type != QEvent::MouseButtonRelease))
        return false;
    auto* mouse = static_cast<QMouseEvent*>(event);
    const std::optional<Vec3> at = floorPointAt(mouse->position());
    FloorPointer pointer;
    pointer.modifiers = mouse->modifiers();
    if (at) pointer.x = at->x(), pointer.y = at->y();
    if (type == QEvent::MouseButtonPress && mouse->button() == Qt::LeftButton) {
        if (mouse->modifiers() & Qt::ControlModifier) {
            if (at) m_floorHandler(pointer);
            return true;  // not an orbit either way
        }
        // A waypoint under the pointer: dragged, not orbited about.
        if (m_goalDrawing.shown)
            for (std::size_t i = 0; i < m_goalDrawing.waypoints.size(); ++i) {
                const QPointF d = pixelOf(m_goalDrawing.waypoints[i]) - mouse->position();
                if (std::hypot(d.x(), d.y()) <= kGrabPixels && at) {
                    m_dragged = static_cast<int>(i);
                    pointer.waypoint = m_dragged;
                    m_floorHandler(pointer);
                    return true;
                }
            }
        return false;
    }
    if (m_dragged < 0) return false;
    pointer.waypoint = m_dragged;
    if (type == QEvent::MouseMove) {
        pointer.phase = FloorPointer::Phase::Move;
        if (at) m_floorHandler(pointer);
        return true;
    }
    if (type == QEvent::MouseButtonRelease && mouse->button() == Qt::LeftButton) {
        pointer.phase = FloorPointer::Phase::Release;
        if (!at) {  // released beyond the horizon: where the last move left it
            pointer.x = m_goalDrawing.waypoints[static_cast<std::size_t>(m_dragged)].x();
            pointer.y = m_goalDrawing.waypoints[static_cast<std::size_t>(m_dragged)].y();
        }
        m_dragged = -1;
        m_floorHandler(pointer);
        return true;
    }
    return false;
}

double Qt3DSceneView::cameraAzimuthDegrees() const { return m_camera->azimuthDegrees(); }

void Qt3DSceneView::clearTrail() {
    m_trail->clear();
    m_trail->flush();
}

void Qt3DSceneView::showSnapshot(const Snapshot& s) {
    if (s.generation != m_generation) {
        m_generation = s.generation;
        m_trail->clear();
    }
    for (const Sample& sample : s.newSamples)
        m_trail->append(QVector3D(static_cast<float>(sample.x[idx::r0]), static_cast<float>(sample.x[idx::r0 + 1]), 0.002f));
    m_trail->flush();

    const Parameters& p = s.parameters;
    const State& x = s.sample.x;
    const Mat3 C1 = rotationMatrix(quatAt(x, idx::p));
    const Mat3 C2 = C1 * rotationMatrix(quatAt(x, idx::q));
    const Mat3 C3 = C2 * rotationAboutZ(x[idx::theta]);
    const QVector3D centre = toQt(vec3At(x, idx::r0));
    m_shell->setTranslation(centre);
    m_shell->setRotation(toQuaternion(C1));
    m_glass->setTranslation(centre);
    m_glass->setRotation(m_shell->rotation());
    m_case->setTranslation(centre);
    m_case->setRotation(toQuaternion(C2));
    m_rotor->setTranslation(centre);
    m_rotor->setRotation(toQuaternion(C3));
    const float r = static_cast<float>(p.r);
    m_axisArrow->set(centre, toQt(s.sample.diagnostics.spinAxis) * (1.7f * r));
    // The shell's rate from the shell's surface along its axis (from the centre it hid in the
    // rotor); H, nearly along the gyro axis, from the floor beside the sphere, not on that arrow.
    const QVector3D rate = toQt(vec3At(x, idx::w1));
    if (m_options.showShellRate && rate.length() > 1e-6f)
        m_rateArrow->set(centre + rate.normalized() * r, rate * 0.15f);  // 0.15 m per rad/s
    else m_rateArrow->set(centre, QVector3D());
    if (m_options.showMomentum)
        m_momentumArrow->set(QVector3D(centre.x(), centre.y() - 1.6f * r, 0), toQt(s.sample.diagnostics.angularMomentum) * 0.5f);
    m_floor->setTranslation(QVector3D(std::round(centre.x()), std::round(centre.y()), 0));
    m_slipCueEntity->setEnabled(s.sample.slipping);
    m_slipCue->setTranslation(QVector3D(centre.x(), centre.y(), 0.003f));
    if (s.sample.slipping != m_shellShowsSlip) {
        m_shellShowsSlip = s.sample.slipping;
        const QColor c = m_shellShowsSlip ? kShellSlipColour : kShellColour;
        m_shellColour->setValue(QVector4D(c.redF(), c.greenF(), c.blueF(), 0.22f));
    }

    m_camera->setSphereCentre(QVector3D(centre.x(), centre.z(), -centre.y()), m_options.follow);  // z-up into y-up
}

void Qt3DSceneView::applyCameraPreset(CameraPreset preset) { m_camera->applyPreset(preset); }

void Qt3DSceneView::captureFrame(std::function<void(const QImage&)> done) {
    Qt3DRender::QRenderCaptureReply* reply = m_capture->requestCapture();
    QObject::connect(reply, &Qt3DRender::QRenderCaptureReply::completed, [bottomUp = m_captureBottomUp, reply, done = std::move(done)]() {
        // Every picture of the 3D view comes through here: the right way up, as on the screen.
        QImage image = reply->image();
        // The RHI renderer's frame keeps the framebuffer's alpha, below 1 where the translucent
        // shell was drawn; the screen shows the colour channels as they are: so does the picture.
        if (image.format() == QImage::Format_RGBA8888_Premultiplied) image.reinterpretAsFormat(QImage::Format_RGBX8888);
        done(bottomUp ? image.mirrored(false, true) : image);
        reply->deleteLater();
    });
}

}  // namespace gyro::ui
