// The code hash the runner's cache keys hold for this stage kind (see babble-codehash).
fn main() {
    babble_codehash::emit();
}
