// The board drawn as a 3D body (a GY-521-like breakout: the PCB, the MPU-6050 package, a pin
// header and the sensor axes) that follows the quaternion. The scene is z up, the earth frame
// the filters use; the camera looks at the board from the front, slightly above.
import * as THREE from "./vendor/three.module.min.js";

export class Board3d {
    /** Throws when the browser has no WebGL. */
    constructor(container) {
        this.renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
        this.renderer.setPixelRatio(window.devicePixelRatio);
        container.appendChild(this.renderer.domElement);
        this.container = container;
        this.scene = new THREE.Scene();
        this.scene.background = new THREE.Color(0x20242c);
        this.camera = new THREE.PerspectiveCamera(40, 1, 0.1, 100);
        this.camera.up.set(0, 0, 1);
        this.camera.position.set(2.4, -3.6, 2.3);
        this.camera.lookAt(0, 0, 0);
        this.scene.add(new THREE.AmbientLight(0xffffff, 0.9));
        const sun = new THREE.DirectionalLight(0xffffff, 2.2);
        sun.position.set(3, -4, 8);
        this.scene.add(sun);
        const grid = new THREE.GridHelper(10, 20, 0x556070, 0x363c48);
        grid.rotation.x = Math.PI / 2; // GridHelper lies in x-z; the earth's horizontal is x-y
        grid.position.z = -1.2;
        this.scene.add(grid);
        this.body = this.makeBoard();
        this.scene.add(this.body);
        this.resize();
        window.addEventListener("resize", () => this.resize());
    }

    makeBoard() {
        const body = new THREE.Group();
        const pcb = new THREE.Mesh(
            new THREE.BoxGeometry(2.1, 1.6, 0.08),
            new THREE.MeshStandardMaterial({ color: 0x1f5fb0, roughness: 0.6 }),
        );
        body.add(pcb);
        const chip = new THREE.Mesh(
            new THREE.BoxGeometry(0.4, 0.4, 0.09),
            new THREE.MeshStandardMaterial({ color: 0x111111, roughness: 0.4 }),
        );
        chip.position.z = 0.085;
        body.add(chip);
        const pinMaterial = new THREE.MeshStandardMaterial({ color: 0xd4af37, metalness: 0.8 });
        for (let i = 0; i < 8; ++i) {
            const pin = new THREE.Mesh(new THREE.CylinderGeometry(0.035, 0.035, 0.5), pinMaterial);
            pin.rotation.x = Math.PI / 2;
            pin.position.set(-0.875 + i * 0.25, 0.68, -0.2);
            body.add(pin);
        }
        const axes = [
            [new THREE.Vector3(1, 0, 0), 0xe04040],
            [new THREE.Vector3(0, 1, 0), 0x40c040],
            [new THREE.Vector3(0, 0, 1), 0x4080ff],
        ];
        for (const [dir, color] of axes) {
            body.add(new THREE.ArrowHelper(dir, new THREE.Vector3(0, 0, 0.1), 1.6, color, 0.25, 0.12));
        }
        return body;
    }

    resize() {
        const w = this.container.clientWidth;
        const h = this.container.clientHeight;
        this.renderer.setSize(w, h);
        this.camera.aspect = w / h;
        this.camera.updateProjectionMatrix();
    }

    /** q = [w, x, y, z], sensor -> earth. */
    show(q) {
        // three.js takes x, y, z, w: the scalar goes last here.
        this.body.quaternion.set(q[1], q[2], q[3], q[0]);
        this.renderer.render(this.scene, this.camera);
    }
}
